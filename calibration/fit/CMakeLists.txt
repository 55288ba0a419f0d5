# calibration/fit/: the replay of collision-free logs through the detector, the threshold
# fits and the calibration made from them (docs/calibration.md); the log format and the
# calibration file are formats/log/ and formats/calibration/, the program is
# apps/tauguard-calibrate/.

# The replay through the firmware detector (double twin) and the fits.
# fits/decompositions.cpp: Eigen's dense decompositions on MatrixXd (JacobiSVD, the QRs, the
# symmetric eigensolver, LDLT, the inverse) behind plain functions, for the fits, for
# identification/ and for their tests. They are large templates, instantiated and optimised
# again in every translation unit that used one; in the asan build (CPU seconds, GCC 12)
# test_identification_core.cpp took 100 s, relative_weights.cpp 37, least_squares_fit.cpp
# 31, identifiability.cpp 30, streaming_lsq.cpp 24; decompositions.cpp takes 55, once.
add_library(tauguard_cal_fit STATIC replay/replay.cpp fits/constant_fit.cpp fits/model_based_fit.cpp fits/time_variant_fit.cpp fits/velocity_fit.cpp
            fits/streaming_lsq.cpp fits/decompositions.cpp fits/fit.cpp)
target_link_libraries(tauguard_cal_fit PUBLIC tauguard_include_root tauguard_log tauguard_robot tauguard_calibration_file tauguard_detector
                      Eigen3::Eigen yaml-cpp)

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
