# hal/fri_shim/: the FRI remote behind tauguard-fri-shim (apps/tauguard-fri-shim/). The
# per-datagram processing and the UDP loop are a library (tests drive the processing without
# sockets, and the fake KRC's end-to-end test runs the server in a thread).
add_library(tauguard_fri_shim STATIC shim_processor.cpp udp_server.cpp report.cpp)
target_link_libraries(tauguard_fri_shim PUBLIC tauguard_include_root tauguard_fri tauguard_detector tauguard_log
                      tauguard_calibration_file)

# --play: trajectory files (formats/trajectory/) sampled into the table the processing
# indexes; robot descriptions in YAML only, so the shim links neither urdfdom nor GiNaC.
add_library(tauguard_fri_shim_play STATIC play_file.cpp)
target_link_libraries(tauguard_fri_shim_play PUBLIC tauguard_fri_shim tauguard_trajectory)
