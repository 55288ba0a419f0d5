# calibration/band/: the model-based band of eq. 3.36 measured (docs/calibration.md, "The
# model-based band"): B_Q from the detector's own velocity/acceleration estimate on noisy
# trajectories (the thesis's Table 3.1 procedure), B_Theta, the per-joint constant; the
# band file; the tauguard-band program is apps/tauguard-band/.
add_library(tauguard_cal_band STATIC
  filter_catalogue.cpp detector_estimator.cpp position_noise.cpp q_errors.cpp startup_transient.cpp
  q_error_run.cpp friction_bound.cpp theta_bounds.cpp band_file.cpp)
# The detector's headers (firmware/detector, header-only) and the generated filter designs
# (firmware/generated/filters), but not tauguard_detector itself: that target links every
# robot's generated model, which the estimator does not call. tauguard_codegen: the derived
# model (base parameter count); formats: robot descriptions, band files, trajectories.
target_include_directories(tauguard_cal_band PRIVATE ${PROJECT_SOURCE_DIR}/firmware/generated)
target_link_libraries(tauguard_cal_band PUBLIC tauguard_include_root tauguard_fixed tauguard_codegen tauguard_trajectory
                      yaml-cpp)
