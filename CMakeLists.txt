cmake_minimum_required(VERSION 3.25)
project(tauguard VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TAUGUARD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TAUGUARD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 warns -Wrestrict inside libstdc++'s std::string operator+ at -O2 and above, a
  # false positive of the compiler (GCC bug 105651), not of our code.
  add_compile_options(-Wno-restrict)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/toolchain/cmake)
include(TauguardDependencies)

enable_testing()

add_subdirectory(codegen)
add_subdirectory(firmware)
add_subdirectory(hal)
add_subdirectory(host_sim)
add_subdirectory(calibration)
add_subdirectory(identification)  # base parameters and friction from data (docs/identification.md)
add_subdirectory(tests)
