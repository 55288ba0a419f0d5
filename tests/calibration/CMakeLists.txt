# Suites of calibration/, one file per room.
include(${CMAKE_CURRENT_SOURCE_DIR}/metric.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/fit.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/band.cmake)
