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
include(TauguardRobots)

enable_testing()

# Every project header outside firmware/ is included with its path from the repository root
# behind a tauguard/ prefix ("tauguard/formats/log/log_reader.hpp"): <build>/include/tauguard
# is a link to the source tree, and tauguard_include_root puts <build>/include on the include
# path. firmware/ keeps its own include roots (firmware/, firmware/generated/): it builds alone
# for a microcontroller, and its generated files stay as they are (docs/layout.md).
set(TAUGUARD_INCLUDE_ROOT ${CMAKE_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${TAUGUARD_INCLUDE_ROOT})
file(CREATE_LINK ${PROJECT_SOURCE_DIR} ${TAUGUARD_INCLUDE_ROOT}/tauguard SYMBOLIC)
add_library(tauguard_include_root INTERFACE)
target_include_directories(tauguard_include_root INTERFACE ${TAUGUARD_INCLUDE_ROOT})

# The floors, bottom up: firmware/ (the detector), formats/ (the files the programs share),
# codegen/, hal/, host_sim/, calibration/, identification/, apps/ (the programs). A folder
# includes only folders below it (tests/structure/ checks).
add_subdirectory(codegen)
add_subdirectory(firmware)
add_subdirectory(robots)  # every robot: its description and detector file (docs/detector-file.md)
add_subdirectory(formats)
add_subdirectory(hal)
add_subdirectory(host_sim)
add_subdirectory(calibration)
add_subdirectory(identification)  # base parameters and friction from data (docs/identification.md)
add_subdirectory(apps)
add_subdirectory(toolchain/package)  # cmake --install: find_package(tauguard) (docs/package.md)
add_subdirectory(tests)
