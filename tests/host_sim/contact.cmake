# tests of host_sim/contact/: ISO/TS 15066 body regions, obstacle, free body part, force
# profiles, recorder.
tauguard_test(test_sim_contact test_contact_models.cpp test_contact_free_body.cpp test_contact_recorder.cpp)
target_link_libraries(test_sim_contact PRIVATE tauguard_sim_contact)
