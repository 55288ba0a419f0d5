# hal/fri_shim/: tauguard-fri-shim, the FRI remote. The per-datagram processing and the
# UDP loop are a library (tests drive the processing without sockets, and the fake KRC's
# end-to-end test runs the server in a thread); the program adds options and signals.
add_library(tauguard_fri_shim STATIC shim_processor.cpp udp_server.cpp shim_options.cpp report.cpp)
target_include_directories(tauguard_fri_shim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tauguard_fri_shim PUBLIC tauguard_fri tauguard_detector tauguard_cal_log tauguard_cal_file)

# --play: trajectory files through host_sim's motion library (its loader and trajectory
# kinds), apart from the processing library, which only indexes the sampled table.
add_library(tauguard_fri_shim_play STATIC play_file.cpp)
target_link_libraries(tauguard_fri_shim_play PUBLIC tauguard_fri_shim tauguard_sim_motion)

add_executable(tauguard-fri-shim fri_shim.cpp)
target_link_libraries(tauguard-fri-shim PRIVATE tauguard_fri_shim tauguard_fri_shim_play)
