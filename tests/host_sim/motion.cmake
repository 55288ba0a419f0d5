# tests of host_sim/motion/: trajectories, the trajectory files (with the thesis tables'
# limit findings) and the controller on a plant simulated in the test.
tauguard_test(test_sim_motion
  test_motion_quintic.cpp test_motion_random.cpp test_motion_sweep.cpp test_motion_fourier.cpp
  test_motion_file.cpp test_motion_controller.cpp)
target_link_libraries(test_sim_motion PRIVATE tauguard_sim_motion)
