# tauguard-sim, the main job's program.
add_executable(tauguard-sim tauguard_sim.cpp)
target_link_libraries(tauguard-sim PRIVATE tauguard_sim_scene)
