# calibration/band/: the model-based band of eq. 3.36 measured (docs/calibration.md, "The
# model-based band"): B_Q from the detector's own velocity/acceleration estimate on noisy
# trajectories (the thesis's Table 3.1 procedure), B_Theta, the per-joint constant; the
# tauguard-band program.
add_library(tauguard_cal_band STATIC
  filter_catalogue.cpp detector_estimator.cpp position_noise.cpp q_errors.cpp startup_transient.cpp
  q_error_run.cpp friction_bound.cpp theta_bounds.cpp band_file.cpp band_options.cpp band_command.cpp)
target_include_directories(tauguard_cal_band PUBLIC ${PROJECT_SOURCE_DIR}/calibration)
# The detector's headers (firmware/detector, header-only) and the generated filter designs
# (firmware/generated/filters), but not tauguard_detector itself: that target links every
# robot's generated model, which the estimator does not call. tauguard_codegen: robot
# descriptions, the band loader, the derived model (base parameter count);
# tauguard_sim_motion: trajectory files.
target_include_directories(tauguard_cal_band PUBLIC ${PROJECT_SOURCE_DIR}/firmware
                           PRIVATE ${PROJECT_SOURCE_DIR}/firmware/generated)
target_link_libraries(tauguard_cal_band PUBLIC tauguard_fixed tauguard_codegen tauguard_sim_motion yaml-cpp)

add_executable(tauguard-band tauguard_band.cpp)
target_link_libraries(tauguard-band PRIVATE tauguard_cal_band)
