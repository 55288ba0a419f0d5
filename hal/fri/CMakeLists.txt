# hal/fri/: the LWR FRI datagram codec (parse and validate measurements, build commands,
# sequence continuity). Plain C++ without heap or exceptions; OS-free, so it is also what the
# libFuzzer target compiles.
add_library(tauguard_fri STATIC rejection.cpp measurement_codec.cpp command_codec.cpp plausibility.cpp)
target_link_libraries(tauguard_fri PUBLIC tauguard_include_root)
# plausibility.cpp reads the LWR's limits and the detector's monitor limits from the
# generated headers: headers only, so no model library is linked.
target_link_libraries(tauguard_fri PRIVATE tauguard_robot_headers)
