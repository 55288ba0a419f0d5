# The Cortex-M images (docs/mcu.md): a separate CMake project, configured with one of the
# toolchain files of toolchain/cmake/ (one build directory per core):
#   cmake -S toolchain/mcu -B build/mcu-m4f -G Ninja --toolchain toolchain/cmake/cortex-m4f.cmake \
#         -DTAUGUARD_GENERATED_ROBOTS_DIR=$PWD/build/release/generated/robots
#   ninja -C build/mcu-m4f
# The host build does exactly this for all three cores (tests/mcu/CMakeLists.txt, as an
# ExternalProject), so that ctest has the images.
#
# Targets:
#   tauguard-replay        the LWR detector image (toolchain/replay/replay_main.cpp), with its
#                          map file, checked by check_image.cmake after every link
#   tauguard-replay-stages the same, timing the generated model's functions and the detector's stages inside each step
#   tauguard-replay-calibrated the same with the shipped calibration's Config in flash instead of received
#   tauguard-bad-heap      (not built by default) the same image plus an object that
#   tauguard-bad-float     allocates, resp. converts a double: their builds must fail, which
#                          the host build's ctest checks (tests/mcu/CMakeLists.txt)
cmake_minimum_required(VERSION 3.25)
project(tauguard_mcu LANGUAGES C CXX)

if(NOT TAUGUARD_MCU_BOARD)
  message(FATAL_ERROR "tauguard_mcu: configure with a toolchain file of toolchain/cmake/ "
                      "(cortex-m3.cmake, cortex-m4f.cmake, cortex-m7.cmake)")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
# -O2 as for the host's generated model (firmware/CMakeLists.txt); -g costs no target memory
# (debug sections are not loaded) and lets the map and a debugger name every byte.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -g -DNDEBUG")
set(CMAKE_C_FLAGS_RELEASE "-O2 -g -DNDEBUG")

get_filename_component(repo ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
# As in the host build: headers outside firmware/ are included as tauguard/<path from the
# repository root>, through a link to the source tree (docs/layout.md).
set(include_root ${CMAKE_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${include_root})
file(CREATE_LINK ${repo} ${include_root}/tauguard SYMBOLIC)
# -fstack-usage: each function's frame (*.su); -fcallgraph-info=su: the same frames with each
# function's callees (*.ci, VCG), which tauguard-mcu-stack sums into the worst-case stack.
add_compile_options(-Wall -Wextra -Wpedantic -fstack-usage -fcallgraph-info=su)

# The firmware: the robot's generated integer-only model and the header-only detector.
# -mgeneral-regs-only: any floating-point type in an expression evaluated at run time is a
# compile error (the configuration's doubles are folded by the compiler, config.hpp).
# The generator puts the model functions the detector calls (observer_terms_fx,
# observer_and_model_terms_fx) in lwr4_model_fx.cpp and the others (regressors and the
# like, the separate inverse dynamics and band, most of the code) in lwr4_model_fx_aux.cpp,
# which an image does not compile.
# The robot's files are made by a host build (toolchain/cmake/TauguardRobots.cmake):
# TAUGUARD_GENERATED_ROBOTS_DIR is its <build>/generated/robots (tests/mcu/CMakeLists.txt
# passes it), or tauguard-gen's --out for the robot's detector file.
# TAUGUARD_MCU_ROBOT: the robot the images are for (default lwr4), any robot of that build.
set(TAUGUARD_MCU_ROBOT lwr4 CACHE STRING "the robot the replay images run the detector of")
set(robot ${TAUGUARD_MCU_ROBOT})
if(NOT TAUGUARD_GENERATED_ROBOTS_DIR OR NOT EXISTS ${TAUGUARD_GENERATED_ROBOTS_DIR}/${robot}/${robot}_detector.hpp)
  message(FATAL_ERROR "tauguard_mcu: TAUGUARD_GENERATED_ROBOTS_DIR ('${TAUGUARD_GENERATED_ROBOTS_DIR}') has no "
                      "${robot}/${robot}_detector.hpp: give a host build's <build>/generated/robots after building it, or run "
                      "tauguard-gen --detector <robot>_detector.yaml --out DIR and give DIR")
endif()
set(robot_dir ${TAUGUARD_GENERATED_ROBOTS_DIR}/${robot})
add_library(firmware_robot STATIC ${robot_dir}/${robot}_model_fx.cpp)
target_include_directories(firmware_robot PUBLIC ${repo}/firmware ${repo}/firmware/generated ${TAUGUARD_GENERATED_ROBOTS_DIR}
                           ${include_root} PRIVATE ${robot_dir})
target_compile_definitions(firmware_robot PUBLIC TAUGUARD_MCU_ROBOT=${robot}
                           TAUGUARD_MCU_ROBOT_HEADER="${robot}/${robot}_detector.hpp")
# -g0: debug info's variable tracking over these long straight-line functions multiplied the
# compile time (more than ten minutes per image); the map file still names every function.
target_compile_options(firmware_robot PRIVATE -mgeneral-regs-only -g0)

# The board: startup code and the mps2 port (UART, timer), semihosting; the image's link
# rules (toolchain/cmake/TauguardImage.cmake, shared with the installed package).
include(${repo}/toolchain/cmake/TauguardImage.cmake)
list(TRANSFORM TAUGUARD_MPS2_BOARD_SOURCES PREPEND ${repo}/ OUTPUT_VARIABLE board_sources)
add_library(board_mps2 STATIC ${board_sources})
target_include_directories(board_mps2 PUBLIC ${include_root})
target_compile_definitions(board_mps2 PUBLIC TAUGUARD_MCU_BOARD_NAME="${TAUGUARD_MCU_BOARD}"
                                             TAUGUARD_MCU_CORE_NAME="${TAUGUARD_MCU_CORE}")
target_compile_options(board_mps2 PRIVATE -mgeneral-regs-only)

# One image: sources, board, linker script, map file, no heap, and the symbol check after linking.
function(tauguard_image name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE firmware_robot board_mps2)
  tauguard_mps2_image_link(${name} LINKER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/linker
                           CHECK_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/check_image.cmake)
endfunction()

set(replay_sources ${repo}/toolchain/replay/replay_main.cpp ${repo}/toolchain/replay/step_timed.cpp)
tauguard_image(tauguard-replay ${replay_sources})
# The same over a model binding that times the generated model's functions inside the step
# (toolchain/replay/timed_model.hpp): the per-stage figures of bench-icount.sh.
tauguard_image(tauguard-replay-stages ${replay_sources})
target_compile_definitions(tauguard-replay-stages PRIVATE TAUGUARD_REPLAY_STAGES=1)
# The product-like image: the calibration robots/calibrations/lwr4.yaml compiled in, its
# Config a constant in flash (toolchain/replay/calibrated_config.hpp; docs/mcu.md).
if(robot STREQUAL "lwr4")  # the shipped calibration is the LWR's
  tauguard_image(tauguard-replay-calibrated ${replay_sources})
  target_compile_definitions(tauguard-replay-calibrated PRIVATE TAUGUARD_REPLAY_CALIBRATED=1)
endif()
# The image's sources cannot take -mgeneral-regs-only: on ARM it rejects every function
# with a double in its signature, constexpr or not, and the detector's headers declare
# DoubleArith and the constexpr quantisation. check_image.cmake finds floating point in
# the linked image instead: helper routines by name, FPU instructions in the disassembly.

# Positive controls of the two checks (tests/mcu/bad/): built only when asked. The bad
# objects hook themselves into the image through a static constructor, so that nothing in
# the replay sources has to know about them and --gc-sections keeps them.
tauguard_image(tauguard-bad-heap ${replay_sources} ${repo}/tests/mcu/bad/uses_heap.cpp)
tauguard_image(tauguard-bad-float ${replay_sources} ${repo}/tests/mcu/bad/uses_float_helper.cpp)
foreach(bad tauguard-bad-heap tauguard-bad-float)
  set_target_properties(${bad} PROPERTIES EXCLUDE_FROM_ALL TRUE)
endforeach()
