# tests of calibration/metric/: the trajectory estimation metric EM[q] (eq. 3.28, 3.32),
# checked against KDL (metric_reference) and the generated LWR model, and tauguard-em.
tauguard_test(test_calibration_metric
  metric_reference.cpp test_metric_time_weight.cpp test_metric_integrand.cpp test_metric_integration.cpp
  test_em_command.cpp)
target_link_libraries(test_calibration_metric PRIVATE tauguard_app_em)

if(TARGET tauguard_models_double)
  tauguard_test(test_calibration_metric_generated metric_reference.cpp test_metric_generated.cpp)
  target_link_libraries(test_calibration_metric_generated PRIVATE tauguard_cal_metric tauguard_models_double)
endif()

# The program as a user runs it: --help, a shipped trajectory end to end, and the exit
# status 2 with the file named for a missing trajectory.
add_test(NAME em_help COMMAND $<TARGET_FILE:tauguard-em> --help)
set_tests_properties(em_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: tauguard-em --robot FILE --trajectory FILE")
add_test(NAME em_runs_ch3_trajectory
         COMMAND $<TARGET_FILE:tauguard-em> --robot robots/lwr4.yaml
                 --trajectory host_sim/trajectories/ch3_lwr_trajectory3.yaml --joints 1,2,4 --per-joint
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(em_runs_ch3_trajectory PROPERTIES
                     PASS_REGULAR_EXPRESSION "EM = [0-9.]+ N m s.*B_Theta term = [0-9.]+ N m s.*per joint")
add_test(NAME em_missing_trajectory_exits_2
         COMMAND ${CMAKE_COMMAND} -DSTATUS=2 -DTEXT=no/such/trajectory.yaml
                 "-DCOMMAND=$<TARGET_FILE:tauguard-em>|--robot|robots/lwr4.yaml|--trajectory|no/such/trajectory.yaml"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_status.cmake
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME em_weight_count_exits_2
         COMMAND ${CMAKE_COMMAND} -DSTATUS=2 -DTEXT=--joint-weights
                 "-DCOMMAND=$<TARGET_FILE:tauguard-em>|--robot|robots/lwr4.yaml|--trajectory|host_sim/trajectories/ch3_lwr_trajectory1.yaml|--joint-weights|1,2"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_status.cmake
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
