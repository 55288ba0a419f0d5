# calibration/fit/: the log format, the fits, the calibration file and header, the replay
# and the whole chain from a host_sim run to a calibrated scene.
tauguard_test(test_calibration_log ${CMAKE_CURRENT_SOURCE_DIR}/test_calibration_log.cpp)
target_link_libraries(test_calibration_log PRIVATE tauguard_log)

tauguard_test(test_calibration_fit ${CMAKE_CURRENT_SOURCE_DIR}/test_calibration_fit.cpp)
target_link_libraries(test_calibration_fit PRIVATE tauguard_cal_fit)

# The header emitted from a fixed calibration file, compiled into the test that compares
# it with the file applied at run time.
set(cal_fixture ${CMAKE_CURRENT_SOURCE_DIR}/data/puma560_calibration.yaml)
set(cal_header_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(OUTPUT ${cal_header_dir}/puma560_calibration.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${cal_header_dir}
  COMMAND $<TARGET_FILE:tauguard-calibrate> --calibration ${cal_fixture} --emit-header ${cal_header_dir}/puma560_calibration.hpp
  DEPENDS tauguard-calibrate ${cal_fixture}
  COMMENT "tauguard-calibrate --emit-header (test fixture)")
tauguard_test(test_calibration_file ${CMAKE_CURRENT_SOURCE_DIR}/test_calibration_file.cpp ${cal_header_dir}/puma560_calibration.hpp)
target_include_directories(test_calibration_file PRIVATE ${cal_header_dir})
target_compile_definitions(test_calibration_file PRIVATE TAUGUARD_CAL_FIXTURE="${cal_fixture}")
target_link_libraries(test_calibration_file PRIVATE tauguard_calibration_file tauguard_detector)

if(TARGET tauguard_sim_scene)
  tauguard_test(test_calibration_end_to_end ${CMAKE_CURRENT_SOURCE_DIR}/test_calibration_end_to_end.cpp)
  target_link_libraries(test_calibration_end_to_end PRIVATE tauguard_cal_fit tauguard_sim_scene)
endif()

# The program's exit status: 2 and the message for a bad log (named with its line, column
# and value) or a bad command line.
add_test(NAME calibrate_exit_status_bad_log
         COMMAND ${CMAKE_COMMAND} -DSTATUS=2 "-DTEXT=bad_log_nan.csv:5: column 2 (q1): value 'nan' is not finite"
                 "-DCOMMAND=$<TARGET_FILE:tauguard-calibrate>|--train|${CMAKE_CURRENT_SOURCE_DIR}/data/bad_log_nan.csv|--out|${CMAKE_CURRENT_BINARY_DIR}/bad_log_nan.yaml"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_status.cmake)
add_test(NAME calibrate_exit_status_bad_option
         COMMAND ${CMAKE_COMMAND} -DSTATUS=2 -DTEXT=--margin
                 "-DCOMMAND=$<TARGET_FILE:tauguard-calibrate>|--train|x.csv|--out|y.yaml|--margin|lots"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_status.cmake)

# The velocity-based fit (eq. 4.45, 4.46, 4.21) on synthetic replays with known answers.
tauguard_test(test_calibration_velocity_fit ${CMAKE_CURRENT_SOURCE_DIR}/test_calibration_velocity_fit.cpp)
target_link_libraries(test_calibration_velocity_fit PRIVATE tauguard_cal_fit)

# The calibration file's velocity-based keys, and the header emitted from a fixture that has
# them, compiled into the test that compares it with the file applied at run time.
set(cal_velocity_fixture ${CMAKE_CURRENT_SOURCE_DIR}/data/lwr4_velocity_calibration.yaml)
add_custom_command(OUTPUT ${cal_header_dir}/lwr4_velocity_calibration.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${cal_header_dir}
  COMMAND $<TARGET_FILE:tauguard-calibrate> --calibration ${cal_velocity_fixture} --emit-header ${cal_header_dir}/lwr4_velocity_calibration.hpp
  DEPENDS tauguard-calibrate ${cal_velocity_fixture}
  COMMENT "tauguard-calibrate --emit-header (velocity test fixture)")
tauguard_test(test_calibration_velocity_file ${CMAKE_CURRENT_SOURCE_DIR}/test_calibration_velocity_file.cpp
              ${cal_header_dir}/lwr4_velocity_calibration.hpp)
target_include_directories(test_calibration_velocity_file PRIVATE ${cal_header_dir})
target_compile_definitions(test_calibration_velocity_file PRIVATE TAUGUARD_CAL_VELOCITY_FIXTURE="${cal_velocity_fixture}"
                           TAUGUARD_CAL_OLD_FIXTURE="${cal_fixture}")
target_link_libraries(test_calibration_velocity_file PRIVATE tauguard_calibration_file tauguard_detector)

# Every shipped calibration's checked-in header is what tauguard-calibrate makes of its file
# now; and the check can fail (a header of another calibration differs).
set(cal_drift_dir ${CMAKE_CURRENT_BINARY_DIR}/calibration_drift)
file(MAKE_DIRECTORY ${cal_drift_dir})
foreach(robot IN LISTS TAUGUARD_CALIBRATIONS)
  add_test(NAME calibration_header_${robot}_up_to_date
           COMMAND sh -c "\"$1\" --calibration robots/calibrations/$2.yaml --emit-header \"$3/$2.hpp\" >/dev/null && cmp \"$3/$2.hpp\" firmware/generated/calibrations/$2_calibration.hpp"
                   sh $<TARGET_FILE:tauguard-calibrate> ${robot} ${cal_drift_dir}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
add_test(NAME calibration_header_drift_is_seen
         COMMAND sh -c "\"$1\" --calibration tests/calibration/data/lwr4_velocity_calibration.yaml --emit-header \"$2/other.hpp\" >/dev/null && ! cmp -s \"$2/other.hpp\" firmware/generated/calibrations/lwr4_calibration.hpp"
                 sh $<TARGET_FILE:tauguard-calibrate> ${cal_drift_dir}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# --model-based as a user runs it: 3 s of the CI scene's collision-free motion logged by
# host_sim, the model-based band's constant fitted per joint and written to the file.
if(TARGET tauguard-sim)
  set(cal_mb_dir ${CMAKE_CURRENT_BINARY_DIR}/model_based)
  file(MAKE_DIRECTORY ${cal_mb_dir})
  add_test(NAME calibrate_model_based_log
           COMMAND $<TARGET_FILE:tauguard-sim> host_sim/scenes/ci-short-lwr.yaml --duration 3 --quiet --no-plots
                   --out ${cal_mb_dir}/sim --log ${cal_mb_dir}/free.csv
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(calibrate_model_based_log PROPERTIES FIXTURES_SETUP cal_model_based)
  add_test(NAME calibrate_model_based_constant
           COMMAND sh -c "\"$1\" --train \"$2/free.csv\" --model-based --out \"$2/cal.yaml\" && grep -c 'model_based: {constant: ' \"$2/cal.yaml\""
                   sh $<TARGET_FILE:tauguard-calibrate> ${cal_mb_dir})
  set_tests_properties(calibrate_model_based_constant PROPERTIES FIXTURES_REQUIRED cal_model_based
                       PASS_REGULAR_EXPRESSION "\\| 1 \\| model_based \\| constant [0-9.]+ \\(max \\|tau_c\\| [0-9.]+\\) \\| 0\\.[0-9]+ \\| 0 \\|.*\n7\n")
  # --families: only those families in the file (7 joints with constant and time-variant,
  # no velocity tables, no constant_sensor), and the checks of both log sets kept in it
  # (2 families x 7 joints x 2 sets); an unknown family refused.
  add_test(NAME calibrate_families_only_those
           COMMAND sh -c "\"$1\" --train \"$2/free.csv\" --eval \"$2/free.csv\" --families constant,time_variant --out \"$2/families.yaml\" --quiet && grep -c -e '    constant: {beta' -e '    time_variant: {' \"$2/families.yaml\" && ! grep -q -e velocity -e constant_sensor \"$2/families.yaml\" && grep -c -e '- {logs: ' \"$2/families.yaml\" && grep -c 'evaluation:' \"$2/families.yaml\""
                   sh $<TARGET_FILE:tauguard-calibrate> ${cal_mb_dir})
  set_tests_properties(calibrate_families_only_those PROPERTIES FIXTURES_REQUIRED cal_model_based
                       PASS_REGULAR_EXPRESSION "\n14\n28\n1\n")
endif()
add_test(NAME calibrate_families_unknown
         COMMAND ${CMAKE_COMMAND} -DSTATUS=2 "-DTEXT=--families: unknown family 'velocty' in 'constant,velocty'"
                 "-DCOMMAND=$<TARGET_FILE:tauguard-calibrate>|--train|x.csv|--out|y.yaml|--families|constant,velocty"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_status.cmake)

if(TARGET tauguard_sim_scene)
  tauguard_test(test_calibration_velocity_end_to_end ${CMAKE_CURRENT_SOURCE_DIR}/test_calibration_velocity_end_to_end.cpp)
  target_link_libraries(test_calibration_velocity_end_to_end PRIVATE tauguard_cal_fit tauguard_sim_scene)
endif()

# --choose-margins and --family-margin (the sensitivity study, docs/results/sensitivity.md): bad use
# is refused with exit status 2 and the option named.
add_test(NAME calibrate_choose_margins_needs_eval
         COMMAND ${CMAKE_COMMAND} -DSTATUS=2 "-DTEXT=--choose-margins needs --eval logs"
                 "-DCOMMAND=$<TARGET_FILE:tauguard-calibrate>|--train|x.csv|--out|y.yaml|--choose-margins|0.1,1"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_status.cmake)
add_test(NAME calibrate_choose_margins_increasing
         COMMAND ${CMAKE_COMMAND} -DSTATUS=2 "-DTEXT=--choose-margins must be increasing"
                 "-DCOMMAND=$<TARGET_FILE:tauguard-calibrate>|--train|x.csv|--eval|z.csv|--out|y.yaml|--choose-margins|1,0.1"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_status.cmake)
add_test(NAME calibrate_family_margin_unknown_family
         COMMAND ${CMAKE_COMMAND} -DSTATUS=2 "-DTEXT=--family-margin expects FAMILY=F"
                 "-DCOMMAND=$<TARGET_FILE:tauguard-calibrate>|--train|x.csv|--out|y.yaml|--family-margin|model=1"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_status.cmake)
add_test(NAME calibrate_held_joints_bad_value
         COMMAND ${CMAKE_COMMAND} -DSTATUS=2 "-DTEXT=--held-joints must be fit or defaults, got 'keep'"
                 "-DCOMMAND=$<TARGET_FILE:tauguard-calibrate>|--train|x.csv|--out|y.yaml|--held-joints|keep"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_status.cmake)
