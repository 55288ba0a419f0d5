# hal/: the interfaces the firmware talks through and the host-side backends (hal/README.md).
# The board ports (mps2/, semihosting/) are built by the MCU project (toolchain/mcu/).

# The interfaces (interfaces/*.hpp): header-only concepts.
add_library(tauguard_hal_interfaces INTERFACE)
target_link_libraries(tauguard_hal_interfaces INTERFACE tauguard_include_root)

# The CAN joint-module protocol (can/): codec and receiver, plain allocation-free code that
# also builds for the MCU (tests/hal/check_can_mcu.cmake).
set(TAUGUARD_CAN_MCU_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/can/protocol.cpp ${CMAKE_CURRENT_SOURCE_DIR}/can/cycle_receiver.cpp
    CACHE INTERNAL "hal/can sources the MCU builds")
add_library(tauguard_can STATIC ${TAUGUARD_CAN_MCU_SOURCES})
target_link_libraries(tauguard_can PUBLIC tauguard_hal_interfaces)
# The bridge to the detector's Input (can/detector_input.hpp, can_joint_bus.hpp): only the
# detector's io and arithmetic headers (firmware/, via tauguard_fixed), not its model
# libraries, so that users that do not run a detector do not link them.
add_library(tauguard_can_detector INTERFACE)
target_link_libraries(tauguard_can_detector INTERFACE tauguard_can tauguard_fixed)
# Emulated joint modules (host: they quantize the simulated robot's doubles).
add_library(tauguard_can_emulator STATIC can/joint_module_emulator.cpp)
target_link_libraries(tauguard_can_emulator PUBLIC tauguard_can)

# Linux backends: the kernel frame path and SocketCAN (socketcan/), the in-process bus on
# the same frame path (inprocess_can/).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_library(tauguard_socketcan STATIC socketcan/linux_can_frame.cpp socketcan/socketcan_channel.cpp)
  target_link_libraries(tauguard_socketcan PUBLIC tauguard_can)
  add_library(tauguard_inprocess_can STATIC inprocess_can/inprocess_bus.cpp inprocess_can/fault_injector.cpp)
  target_link_libraries(tauguard_inprocess_can PUBLIC tauguard_socketcan)
endif()

# The LWR's Fast Research Interface: the datagram codec (fri/) and tauguard-fri-shim
# (fri_shim/), docs/fri-shim.md.
add_subdirectory(fri)
if(TARGET tauguard_detector)  # the shim runs the detector (generated models needed)
  add_subdirectory(fri_shim)
endif()
