# host_sim/fri_krc/: the fake KUKA controller that plays FRI over UDP from the simulated
# LWR, for the FRI shim's end-to-end test and latency benchmark (docs/fri-shim.md).
add_library(tauguard_sim_fri_krc STATIC lwr_datagram.cpp krc_socket.cpp fake_krc.cpp)
target_include_directories(tauguard_sim_fri_krc PUBLIC ${PROJECT_SOURCE_DIR}/host_sim)
target_link_libraries(tauguard_sim_fri_krc PUBLIC tauguard_fri tauguard_sim_plant tauguard_sim_motion tauguard_sim_contact)

add_executable(tauguard-fake-krc tauguard_fake_krc.cpp)
target_link_libraries(tauguard-fake-krc PRIVATE tauguard_sim_fri_krc)
target_compile_definitions(tauguard-fake-krc PRIVATE TAUGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
