# hal/: the CAN joint-module protocol, its backends and the fault injection (docs/can-protocol.md).

# Like tauguard_test, without the test support library: these suites need neither KDL nor
# the CAS, and without their shared libraries each test process starts several times
# faster (ctest runs every test case as its own process; it matters most under ASan).
function(tauguard_hal_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(suite crc protocol)
  tauguard_hal_test(test_can_${suite} test_can_${suite}.cpp)
  target_link_libraries(test_can_${suite} PRIVATE tauguard_can)
endforeach()
tauguard_hal_test(test_telemetry_ring test_telemetry_ring.cpp)
target_link_libraries(test_telemetry_ring PRIVATE tauguard_hal_interfaces)
tauguard_hal_test(test_can_receiver test_can_receiver.cpp)
target_link_libraries(test_can_receiver PRIVATE tauguard_can_detector)
if(TARGET tauguard_inprocess_can)
  tauguard_hal_test(test_can_bus test_can_bus.cpp)
  target_link_libraries(test_can_bus PRIVATE tauguard_inprocess_can tauguard_can_emulator tauguard_can_detector)
  tauguard_hal_test(test_socketcan test_socketcan.cpp)
  target_link_libraries(test_socketcan PRIVATE tauguard_socketcan)
endif()

# The codec and receiver build for the MCU: compiled with the Cortex-M toolchain for the M4
# (no exceptions, no RTTI, soft-float ABI so that any floating point would show up as a
# call to a libgcc helper), and their objects checked for heap, exception, RTTI, stdio and
# floating-point symbols. Only in the plain build: the cross compile does not change with
# the host's sanitizer flags.
find_program(TAUGUARD_ARM_GXX_FOR_CAN arm-none-eabi-g++)
find_program(TAUGUARD_ARM_NM_FOR_CAN arm-none-eabi-nm)
if(TAUGUARD_SANITIZE)
  # nothing: see above
elseif(TAUGUARD_ARM_GXX_FOR_CAN AND TAUGUARD_ARM_NM_FOR_CAN)
  add_test(NAME can_codec_builds_for_cortex_m4
           COMMAND ${CMAKE_COMMAND} -DCXX=${TAUGUARD_ARM_GXX_FOR_CAN} -DNM=${TAUGUARD_ARM_NM_FOR_CAN}
                   -DINCLUDE_ROOT=${TAUGUARD_INCLUDE_ROOT} -DFIRMWARE=${PROJECT_SOURCE_DIR}/firmware
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/can_mcu
                   "-DSOURCES=${TAUGUARD_CAN_MCU_SOURCES};${CMAKE_CURRENT_SOURCE_DIR}/can_mcu_templates.cpp"
                   -DSYMBOL_CHECK=${PROJECT_SOURCE_DIR}/tests/firmware/check_firmware_symbols.cmake
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_can_mcu.cmake)
  # ... and the check fails on floating point: the positive control.
  add_test(NAME can_mcu_check_detects_floating_point
           COMMAND ${CMAKE_COMMAND} -DCXX=${TAUGUARD_ARM_GXX_FOR_CAN} -DNM=${TAUGUARD_ARM_NM_FOR_CAN}
                   -DINCLUDE_ROOT=${TAUGUARD_INCLUDE_ROOT} -DFIRMWARE=${PROJECT_SOURCE_DIR}/firmware
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/can_mcu_control
                   -DSOURCES=${CMAKE_CURRENT_SOURCE_DIR}/uses_double_for_mcu_check.cpp
                   -DSYMBOL_CHECK=${PROJECT_SOURCE_DIR}/tests/firmware/check_firmware_symbols.cmake
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_can_mcu.cmake)
  set_tests_properties(can_mcu_check_detects_floating_point PROPERTIES WILL_FAIL TRUE)
else()
  add_test(NAME can_codec_builds_for_cortex_m4
           COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: arm-none-eabi-g++ or arm-none-eabi-nm not found; bash toolchain/install-deps.sh installs gcc-arm-none-eabi")
  set_tests_properties(can_codec_builds_for_cortex_m4 PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()

# Fault injection into a running host_sim scene: tests/host_sim/test_scene_can.cpp and
# tauguard-sim --can-faults (docs/can-protocol.md).
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.cmake)
