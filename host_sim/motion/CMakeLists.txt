# host_sim/motion/: trajectories (via points, random quintics, constant-velocity sweeps, the
# trajectory file format) and the joint controller with the thesis's gain presets.
add_library(tauguard_sim_motion STATIC
  quintic.cpp via_points.cpp random_quintic.cpp sweep.cpp fourier.cpp limit_check.cpp trajectory_file.cpp
  gains.cpp controller.cpp)
target_include_directories(tauguard_sim_motion PUBLIC ${PROJECT_SOURCE_DIR}/host_sim)
# tauguard_codegen for RobotDescription (limits of random trajectories and of the check).
target_link_libraries(tauguard_sim_motion PUBLIC Eigen3::Eigen tauguard_codegen PRIVATE yaml-cpp)
