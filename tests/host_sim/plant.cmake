# tests of host_sim/plant/
tauguard_test(test_plant_dynamics ${CMAKE_CURRENT_LIST_DIR}/test_plant_dynamics.cpp)
target_link_libraries(test_plant_dynamics PRIVATE tauguard_sim_plant)
tauguard_test(test_plant_friction_sensors ${CMAKE_CURRENT_LIST_DIR}/test_plant_friction_sensors.cpp)
target_link_libraries(test_plant_friction_sensors PRIVATE tauguard_sim_plant)
tauguard_test(test_plant_integration ${CMAKE_CURRENT_LIST_DIR}/test_plant_integration.cpp)
target_link_libraries(test_plant_integration PRIVATE tauguard_sim_plant)

# Timing of the plant's hot path (not a ctest): build the target and run it.
add_executable(bench_plant ${PROJECT_SOURCE_DIR}/tests/benchmarks/bench_plant.cpp)
target_link_libraries(bench_plant PRIVATE tauguard_sim_plant benchmark::benchmark)
target_compile_definitions(bench_plant PRIVATE TAUGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TAUGUARD_SANITIZE)
  set_target_properties(bench_plant PROPERTIES EXCLUDE_FROM_ALL TRUE)  # timings mean nothing there
endif()
