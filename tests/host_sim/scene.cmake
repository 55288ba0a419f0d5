# tests of host_sim/scene/ and the tauguard-sim program.
tauguard_test(test_scene_score test_scene_score.cpp)
target_link_libraries(test_scene_score PRIVATE tauguard_sim_scene)
tauguard_test(test_scene_model_error test_scene_model_error.cpp)
target_link_libraries(test_scene_model_error PRIVATE tauguard_sim_scene)
tauguard_test(test_scene_file test_scene_file.cpp)
target_link_libraries(test_scene_file PRIVATE tauguard_sim_scene)
tauguard_test(test_scene_reference test_scene_reference.cpp)
target_link_libraries(test_scene_reference PRIVATE tauguard_sim_scene)
tauguard_test(test_scene_run test_scene_run.cpp)
target_link_libraries(test_scene_run PRIVATE tauguard_sim_scene)
# A scene's tool as the detector's payload parameters, against the robot generated with it.
tauguard_test(test_scene_tool test_scene_tool.cpp)
target_link_libraries(test_scene_tool PRIVATE tauguard_sim_scene tauguard_cal_fit)
# The scene over the CAN joint-module protocol, and the fault injection in a running scene.
tauguard_test(test_scene_can test_scene_can.cpp)
target_link_libraries(test_scene_can PRIVATE tauguard_sim_scene)

# The program as a user runs it: --help, a bad scene's message, and the CI scene end to end
# (its tables and plots written).
add_test(NAME sim_help COMMAND $<TARGET_FILE:tauguard-sim> --help)
set_tests_properties(sim_help PROPERTIES PASS_REGULAR_EXPRESSION "Usage: tauguard-sim SCENE.yaml")
add_test(NAME sim_rejects_unknown_option COMMAND $<TARGET_FILE:tauguard-sim> --frobnicate)
set_tests_properties(sim_rejects_unknown_option PROPERTIES WILL_FAIL TRUE)
add_test(NAME sim_runs_ci_scene
         COMMAND $<TARGET_FILE:tauguard-sim> host_sim/scenes/ci-short-lwr.yaml --quiet
                 --out ${CMAKE_CURRENT_BINARY_DIR}/sim_ci_scene
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sim_runs_ci_scene PROPERTIES
                     PASS_REGULAR_EXPRESSION "ci-short-lwr_constant.png")

# The CAN fault-injection campaign as a user runs it (docs/can-protocol.md): a few per error
# on the CI scene, the PASS line printed; and a bad --bus refused.
add_test(NAME sim_can_faults_ci_scene
         COMMAND $<TARGET_FILE:tauguard-sim> host_sim/scenes/ci-short-lwr.yaml --can-faults 5 --quiet
                 --out ${CMAKE_CURRENT_BINARY_DIR}/sim_can_faults
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sim_can_faults_ci_scene PROPERTIES PASS_REGULAR_EXPRESSION "PASS: every injected error detected")
add_test(NAME sim_rejects_unknown_bus COMMAND $<TARGET_FILE:tauguard-sim> host_sim/scenes/ci-short-lwr.yaml --bus lin
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sim_rejects_unknown_bus PROPERTIES PASS_REGULAR_EXPRESSION "--bus must be direct or can")

# The sensitivity analysis (issue 6) on constructed scores, and the campaign fields it uses.
tauguard_test(test_scene_sensitivity test_scene_sensitivity.cpp)
target_link_libraries(test_scene_sensitivity PRIVATE tauguard_sim_scene)

# The sensitivity chain as a user runs it (toolchain/sensitivity-lwr.sh: logs, margin ladder,
# calibration, campaign with --sensitivity) on seconds of motion; and bad input refused.
add_test(NAME sensitivity_chain_short
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sensitivity_chain_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/sensitivity_chain)
# One run of a campaign as a scene (--run): its plots written; a run the campaign does not
# have, and --run on a scene, refused.
add_test(NAME sim_campaign_one_run
         COMMAND $<TARGET_FILE:tauguard-sim> tests/host_sim/data/sensitivity-ci.yaml --run 2 --quiet
                 --out ${CMAKE_CURRENT_BINARY_DIR}/sim_campaign_one_run
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sim_campaign_one_run PROPERTIES PASS_REGULAR_EXPRESSION "sensitivity-ci-run2_constant.png")
add_test(NAME sim_campaign_run_out_of_range
         COMMAND $<TARGET_FILE:tauguard-sim> tests/host_sim/data/sensitivity-ci.yaml --run 4 --quiet
                 --out ${CMAKE_CURRENT_BINARY_DIR}/sim_campaign_run_out_of_range
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sim_campaign_run_out_of_range PROPERTIES
                     PASS_REGULAR_EXPRESSION "no run 4: the campaign has runs 1..3 \\(2 with collisions, then 1 collision-free\\)")
add_test(NAME sim_run_needs_campaign
         COMMAND $<TARGET_FILE:tauguard-sim> host_sim/scenes/ci-short-lwr.yaml --run 1
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sim_run_needs_campaign PROPERTIES PASS_REGULAR_EXPRESSION "--run is for campaign files")
add_test(NAME sim_sensitivity_needs_campaign
         COMMAND $<TARGET_FILE:tauguard-sim> host_sim/scenes/ci-short-lwr.yaml --sensitivity
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sim_sensitivity_needs_campaign PROPERTIES PASS_REGULAR_EXPRESSION "--sensitivity is for campaign files")
add_test(NAME sim_sensitivity_bad_bins
         COMMAND $<TARGET_FILE:tauguard-sim> host_sim/scenes/campaign-lwr.yaml --sensitivity --bins 1,4,2
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sim_sensitivity_bad_bins PROPERTIES PASS_REGULAR_EXPRESSION "edges must increase, got 4 then 2")
add_test(NAME sim_sensitivity_bins_not_number
         COMMAND $<TARGET_FILE:tauguard-sim> host_sim/scenes/campaign-lwr.yaml --sensitivity --bins 1,x
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sim_sensitivity_bins_not_number PROPERTIES PASS_REGULAR_EXPRESSION "--bins: not a number: 'x'")
add_test(NAME sensitivity_script_bad_margins
         COMMAND ${CMAKE_COMMAND} -E env NO_BUILD=1 BUILD_DIR=${PROJECT_BINARY_DIR} "MARGINS=0.5 0.1"
                 OUT=${CMAKE_CURRENT_BINARY_DIR}/sensitivity_bad bash toolchain/sensitivity-lwr.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sensitivity_script_bad_margins PROPERTIES PASS_REGULAR_EXPRESSION "MARGINS must be increasing")
