# A robot added from outside the repository's robot folders (issue 22; docs/detector-file.md):
# the two-joint test arm's files (arm2/) are copied to the build tree at configure time and
# added from there with tauguard_add_robot, as a user's own robot would be
# (-DTAUGUARD_EXTRA_ROBOTS does the same). Nothing under firmware/, host_sim/, calibration/,
# identification/ or hal/ knows it: the build generates its model, binding and defaults and
# puts it in the registry, and the tests below run it through a host_sim scene with a
# collision, its --log, tauguard-calibrate on that log and the scene again with the
# calibration. (generator_check_test_arm2 in tests/CMakeLists.txt checks its generated files.)
set(arm2 ${CMAKE_BINARY_DIR}/extra-robots/test_arm2)
file(GLOB arm2_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/arm2/*.yaml)
file(COPY ${arm2_files} DESTINATION ${arm2})
tauguard_add_robot(DETECTOR ${arm2}/test_arm2_detector.yaml)
# The same arm with large rotor inertias, for the test that r_s is unchanged by them
# (test_rotor_inertia_split, added in tests/CMakeLists.txt with the other GoogleTest suites).
tauguard_add_robot(DETECTOR ${arm2}/test_arm2_rotor_detector.yaml)

set(work ${CMAKE_BINARY_DIR}/test-output/extra_robot)
file(MAKE_DIRECTORY ${work})
# The collision-free run and its log (the detector's Input every cycle).
add_test(NAME extra_robot_scene_log
         COMMAND tauguard-sim ${arm2}/test_arm2_free.yaml --out ${work}/free --log ${work}/free.csv --no-plots)
# No family raises an alarm (0 false alarms) and the detector sees no fault.
set(no_false_alarm "\\| decision \\| 0 of 0 \\| 0 \\| 0 \\| 0 \\|")
set(detected "\\| decision \\| 1 of 1 \\| 0 \\| 0 \\| 0 \\|")
set_tests_properties(extra_robot_scene_log PROPERTIES FIXTURES_SETUP extra_robot_log
                     PASS_REGULAR_EXPRESSION "${no_false_alarm}" FAIL_REGULAR_EXPRESSION "detector faults seen")
# The push is detected on the robot's own defaults.
add_test(NAME extra_robot_scene_detects_the_push
         COMMAND tauguard-sim ${arm2}/test_arm2_push.yaml --out ${work}/push --no-plots)
set_tests_properties(extra_robot_scene_detects_the_push PROPERTIES PASS_REGULAR_EXPRESSION "${detected}"
                     FAIL_REGULAR_EXPRESSION "detector faults seen")
# Calibration from the log: the replay through the robot's detector, the fits, the file.
add_test(NAME extra_robot_calibrates_from_its_log
         COMMAND tauguard-calibrate --train ${work}/free.csv --robot test_arm2 --families constant,constant_sensor
                 --out ${work}/test_arm2_calibration.yaml)
set_tests_properties(extra_robot_calibrates_from_its_log PROPERTIES FIXTURES_REQUIRED extra_robot_log
                     FIXTURES_SETUP extra_robot_calibration PASS_REGULAR_EXPRESSION "test_arm2_calibration.yaml")
# ... and the push is still detected with the fitted thresholds.
add_test(NAME extra_robot_scene_with_its_calibration
         COMMAND tauguard-sim ${arm2}/test_arm2_push.yaml --out ${work}/push-calibrated --no-plots
                 --calibration ${work}/test_arm2_calibration.yaml)
set_tests_properties(extra_robot_scene_with_its_calibration PROPERTIES FIXTURES_REQUIRED extra_robot_calibration
                     PASS_REGULAR_EXPRESSION "${detected}" FAIL_REGULAR_EXPRESSION "detector faults seen")

# ... and with a gripper held for the run (the scene's tool, the detector's payload
# parameters): the push is still detected and nothing else alarms.
add_test(NAME extra_robot_scene_with_a_tool_detects_the_push
         COMMAND tauguard-sim ${arm2}/test_arm2_push_tool.yaml --out ${work}/push-tool --no-plots)
set_tests_properties(extra_robot_scene_with_a_tool_detects_the_push PROPERTIES
                     PASS_REGULAR_EXPRESSION "robot `test_arm2` holding a 1 kg tool \\(the detector's payload\\).*${detected}"
                     FAIL_REGULAR_EXPRESSION "detector faults seen")

# The UR5e, a shipped robot from its published URDF (robots/ur5e_detector.yaml): its scene
# runs, the push is detected and nothing else raises an alarm.
add_test(NAME shipped_ur5e_scene_detects_the_push
         COMMAND tauguard-sim host_sim/scenes/ur5e-push.yaml --out ${work}/ur5e-push --no-plots
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(shipped_ur5e_scene_detects_the_push PROPERTIES PASS_REGULAR_EXPRESSION "${detected}")

# Two robots of one name are refused when the build is configured, naming both files.
add_test(NAME robot_name_clash_is_an_error
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/name_clash -B ${work}/name_clash
                 -DTAUGUARD_SOURCE_DIR=${PROJECT_SOURCE_DIR})
set_tests_properties(robot_name_clash_is_an_error PROPERTIES
                     PASS_REGULAR_EXPRESSION "robot 'puma560' of[ \n]+[^ ]*another_puma560_detector.yaml[ \n]+clashes[ \n]+with[ \n]+the[ \n]+robot[ \n]+of[ \n]+[^ ]*robots/puma560_detector.yaml")

# The Franka Emika Panda (robots/panda_detector.yaml; Gaz et al. 2019's model and sigmoid
# friction, in the plant and in both observers): the push is detected, nothing else alarms.
add_test(NAME shipped_panda_scene_detects_the_push
         COMMAND tauguard-sim host_sim/scenes/panda-push.yaml --out ${work}/panda-push --no-plots
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(shipped_panda_scene_detects_the_push PROPERTIES PASS_REGULAR_EXPRESSION "${detected}"
                     FAIL_REGULAR_EXPRESSION "detector faults seen")
