# host_sim/motion/: the joint controller with the thesis's gain presets (the trajectories it
# follows are formats/trajectory/).
add_library(tauguard_sim_motion STATIC gains.cpp controller.cpp)
target_link_libraries(tauguard_sim_motion PUBLIC tauguard_include_root tauguard_trajectory tauguard_formats_common
                      Eigen3::Eigen)
