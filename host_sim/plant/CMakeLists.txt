# host_sim/plant/: the simulated robot (true dynamics, friction, sensors, integrator).
add_library(tauguard_sim_plant STATIC rigid_body.cpp friction.cpp sensors.cpp plant.cpp)
target_link_libraries(tauguard_sim_plant PUBLIC tauguard_include_root)
target_link_libraries(tauguard_sim_plant PUBLIC tauguard_robot tauguard_formats_common)
# The sigmoid friction law is the detector's own (firmware/detector/sigmoid.hpp, header-only),
# whose includes are rooted in firmware/.
target_link_libraries(tauguard_sim_plant PRIVATE tauguard_fixed)
