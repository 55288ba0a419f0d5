# host_sim/fri_krc/: the fake KUKA controller that plays FRI over UDP from the simulated
# LWR, for the FRI shim's end-to-end test and latency benchmark (docs/fri-shim.md).
add_library(tauguard_sim_fri_krc STATIC lwr_datagram.cpp krc_socket.cpp fake_krc.cpp)
target_link_libraries(tauguard_sim_fri_krc PUBLIC tauguard_include_root)
target_link_libraries(tauguard_sim_fri_krc PUBLIC tauguard_fri tauguard_sim_plant tauguard_sim_motion tauguard_sim_contact
                      tauguard_robot_urdf)

