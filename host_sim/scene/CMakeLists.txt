# Scenes: the scene file, the model error, the run loop around the firmware detector, the
# scoring against ground truth, the results tables and the plots.
add_library(tauguard_sim_scene STATIC
  scene_spec.cpp detector_settings.cpp model_error.cpp run_scene.cpp score.cpp report.cpp reference.cpp html_report.cpp
  plots.cpp campaign.cpp
  sensitivity.cpp
  can_fault_runs.cpp)
target_link_libraries(tauguard_sim_scene PUBLIC tauguard_include_root)
target_link_libraries(tauguard_sim_scene PUBLIC tauguard_sim_plant tauguard_sim_motion tauguard_sim_contact
                      tauguard_detector tauguard_robot_urdf yaml-cpp tauguard_sim_can_link)
# The log writer and the calibration file (formats/).
target_link_libraries(tauguard_sim_scene PUBLIC tauguard_log tauguard_calibration_file)
