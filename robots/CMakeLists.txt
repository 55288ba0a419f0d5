# The shipped robots: each <name>_detector.yaml here is a robot of every host program
# (toolchain/cmake/TauguardRobots.cmake); adding one touches this folder only.
file(GLOB detector_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_detector.yaml)
list(SORT detector_files)
foreach(file IN LISTS detector_files)
  tauguard_add_robot(DETECTOR ${file})
endforeach()

# A model only, for tests: the LWR with some inertial parameters zero, whose base
# parameters change pattern (tests/codegen/).
tauguard_add_robot(NAME lwr4_zero_pattern DESCRIPTION lwr4_zero_pattern.yaml MODEL_BAND lwr4_zero_pattern_model_band.yaml)

# Robots outside the repository, in every host program of this build:
#   cmake --preset release -DTAUGUARD_EXTRA_ROBOTS="/path/a_detector.yaml;/path/b_detector.yaml"
set(TAUGUARD_EXTRA_ROBOTS "" CACHE STRING "detector files of robots outside the repository (docs/detector-file.md)")
foreach(file IN LISTS TAUGUARD_EXTRA_ROBOTS)
  tauguard_add_robot(DETECTOR ${file})
endforeach()
