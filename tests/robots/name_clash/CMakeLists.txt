# Configured by ctest robot_name_clash_is_an_error (tests/robots/CMakeLists.txt): two
# detector files naming one robot must stop the configuration, naming both files.
cmake_minimum_required(VERSION 3.25)
project(tauguard_name_clash LANGUAGES NONE)
list(APPEND CMAKE_MODULE_PATH ${TAUGUARD_SOURCE_DIR}/toolchain/cmake)
include(TauguardRobots)
# The targets tauguard_add_robot adds to (firmware/CMakeLists.txt makes them in the real build).
add_custom_target(tauguard_generated_robots)
add_custom_target(tauguard-gen)
add_library(tauguard_models_double INTERFACE)
add_library(tauguard_models_fixed INTERFACE)
tauguard_add_robot(DETECTOR ${TAUGUARD_SOURCE_DIR}/robots/puma560_detector.yaml)
tauguard_add_robot(DETECTOR ${CMAKE_CURRENT_SOURCE_DIR}/another_puma560_detector.yaml)
