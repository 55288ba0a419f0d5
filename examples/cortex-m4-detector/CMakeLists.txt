# An out-of-tree firmware project over the installed tauguard package (docs/package.md): a
# Cortex-M4F image of the detector for a robot of its own (robot/), for QEMU's mps2-an386.
#   cmake --install <tauguard build> --prefix <P>
#   cmake -S examples/cortex-m4-detector -B build-example -G Ninja -DCMAKE_PREFIX_PATH=<P> \
#         --toolchain <P>/share/tauguard/toolchain/cortex-m4f.cmake
#   cmake --build build-example
#   qemu-system-arm -M mps2-an386 -nographic -monitor none -semihosting-config enable=on,target=native \
#         -kernel build-example/arm3-detector.elf
# tests/package/ does exactly this in CI.
cmake_minimum_required(VERSION 3.25)
project(arm3_firmware LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

find_package(tauguard 0.1 CONFIG REQUIRED)

# The robot: its description, model band and detector file; the build generates its model,
# binding and defaults (tauguard_robot_arm3: the integer-only model and the detector).
tauguard_add_robot(DETECTOR robot/arm3_detector.yaml)

add_executable(arm3-detector main.cpp)
target_compile_options(arm3-detector PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(arm3-detector PRIVATE tauguard_robot_arm3 tauguard::can)
tauguard_mps2_image(arm3-detector)
