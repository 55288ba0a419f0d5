# GoogleTest suites. Each suite is one executable; ctest runs them all.
add_library(tauguard_test_support STATIC
  support/kdl_reference.cpp support/random_arm.cpp support/model_eval.cpp support/robots.cpp)
target_include_directories(tauguard_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tauguard_test_support PUBLIC tauguard_codegen PkgConfig::OROCOS_KDL GTest::gtest)
target_compile_definitions(tauguard_test_support PUBLIC TAUGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

include(GoogleTest)
function(tauguard_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tauguard_test_support GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

tauguard_test(test_expr codegen/test_expr.cpp)
tauguard_test(test_robot_description codegen/test_robot_description.cpp)
tauguard_test(test_urdf codegen/test_urdf.cpp)
tauguard_test(test_model_vs_kdl codegen/test_model_vs_kdl.cpp)
tauguard_test(test_base_parameters codegen/test_base_parameters.cpp)
if(TARGET tauguard_models_double)
  tauguard_test(test_generated_models codegen/test_generated_models.cpp)
  target_link_libraries(test_generated_models PRIVATE tauguard_models_double)
  tauguard_test(test_generated_drift codegen/test_generated_drift.cpp)

  # The generator's own drift check, as a user runs it.
  foreach(robot IN LISTS TAUGUARD_ROBOTS)
    add_test(NAME generator_check_${robot}
             COMMAND $<TARGET_FILE:tauguard-gen> --quiet --check --robot robots/${robot}.yaml
                     --out firmware/generated --source-root .
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endforeach()

  add_executable(bench_model benchmarks/bench_model.cpp)
  target_link_libraries(bench_model PRIVATE tauguard_test_support tauguard_models_double benchmark::benchmark)
endif()
