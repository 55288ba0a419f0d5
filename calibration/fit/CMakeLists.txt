# calibration/fit/: collision-free logs, their replay through the detector, the threshold
# fits, the calibration file and the tauguard-calibrate program (docs/calibration.md).

# The log format alone, with no dependency beyond the standard library: host_sim (and the
# FRI shim) write logs through it without depending on the fits, Eigen or the detector.
add_library(tauguard_cal_log STATIC log/log_format.cpp log/log_writer.cpp log/log_reader.cpp)
target_include_directories(tauguard_cal_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The calibration file (YAML, header emission, applying it to Parameters<N>): host_sim's
# scenes read it, so it depends only on yaml-cpp and the detector's parameter headers.
add_library(tauguard_cal_file STATIC file/calibration_yaml.cpp file/emit_header.cpp file/sha256.cpp)
target_include_directories(tauguard_cal_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tauguard_cal_file PUBLIC yaml-cpp tauguard_detector PRIVATE PkgConfig::LIBCRYPTO)

# The replay through the firmware detector (double twin) and the fits.
# fits/decompositions.cpp: Eigen's dense decompositions on MatrixXd (JacobiSVD, the QRs, the
# symmetric eigensolver, LDLT, the inverse) behind plain functions, for the fits, for
# identification/ and for their tests. They are large templates, instantiated and optimised
# again in every translation unit that used one; in the asan build (CPU seconds, GCC 12)
# test_identification_core.cpp took 100 s, relative_weights.cpp 37, least_squares_fit.cpp
# 31, identifiability.cpp 30, streaming_lsq.cpp 24; decompositions.cpp takes 55, once.
add_library(tauguard_cal_fit STATIC replay/replay.cpp fits/constant_fit.cpp fits/model_based_fit.cpp fits/time_variant_fit.cpp fits/velocity_fit.cpp
            fits/streaming_lsq.cpp fits/decompositions.cpp fits/fit.cpp
            tools/report.cpp)
target_include_directories(tauguard_cal_fit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tauguard_cal_fit PUBLIC tauguard_cal_log tauguard_cal_file tauguard_detector Eigen3::Eigen yaml-cpp)

add_executable(tauguard-calibrate tools/tauguard_calibrate.cpp)
target_link_libraries(tauguard-calibrate PRIVATE tauguard_cal_fit)

# Shipped calibrations: robots/calibrations/<robot>.yaml and their C++ headers, checked in
# under firmware/generated/calibrations/ (the calibrated MCU image compiles one; docs/mcu.md),
# rewritten by the regenerate target and drift-checked by ctest calibration_header_<robot>_up_to_date.
set(TAUGUARD_CALIBRATIONS lwr4 CACHE INTERNAL "robots with a shipped calibration and its checked-in header")
set(cal_regen_commands)
foreach(robot IN LISTS TAUGUARD_CALIBRATIONS)
  list(APPEND cal_regen_commands COMMAND $<TARGET_FILE:tauguard-calibrate> --calibration robots/calibrations/${robot}.yaml
       --emit-header firmware/generated/calibrations/${robot}_calibration.hpp)
endforeach()
add_custom_target(regenerate_calibrations ${cal_regen_commands}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Regenerating firmware/generated/calibrations from robots/calibrations/*.yaml"
  VERBATIM)
add_dependencies(regenerate regenerate_calibrations)
