# host_sim/contact/: collision models (ISO/TS 15066 body regions as spring-dampers, fixed or
# as a free body part; scheduled force profiles) and the recorder of the ground-truth contacts.
add_library(tauguard_sim_contact STATIC body_regions.cpp obstacle.cpp free_body.cpp force_profile.cpp recorder.cpp)
target_link_libraries(tauguard_sim_contact PUBLIC tauguard_include_root)
target_link_libraries(tauguard_sim_contact PUBLIC Eigen3::Eigen)
