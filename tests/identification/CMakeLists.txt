# Suites of identification/ (docs/identification.md). Synthetic data from the generated
# models with known parameters and seeded noise; together well under 10 s in release.
if(TARGET tauguard_identification)
  foreach(suite core data mass_gravity friction)
    tauguard_test(test_identification_${suite} ${CMAKE_CURRENT_SOURCE_DIR}/test_identification_${suite}.cpp)
    target_link_libraries(test_identification_${suite} PRIVATE tauguard_identification)
  endforeach()
endif()

if(TARGET tauguard-identify)
  tauguard_test(test_identify_command ${CMAKE_CURRENT_SOURCE_DIR}/test_identify_command.cpp)
  target_link_libraries(test_identify_command PRIVATE tauguard_identification)
  target_compile_definitions(test_identify_command PRIVATE TAUGUARD_IDENTIFY_EXE="$<TARGET_FILE:tauguard-identify>"
                             TAUGUARD_VALIDATE_EXE="$<TARGET_FILE:tauguard-identify-validate>")
  add_dependencies(test_identify_command tauguard-identify tauguard-identify-validate)
endif()

if(TARGET tauguard_identification_excitation)
  tauguard_test(test_identification_excitation ${CMAKE_CURRENT_SOURCE_DIR}/test_identification_excitation.cpp)
  target_link_libraries(test_identification_excitation PRIVATE tauguard_identification_excitation)
endif()

# tauguard-friction on a short simulated sweep of the LWR's A1 (host_sim writes the log).
if(TARGET tauguard-friction AND TARGET tauguard_sim_scene)
  tauguard_test(test_friction_command ${CMAKE_CURRENT_SOURCE_DIR}/test_friction_command.cpp)
  target_link_libraries(test_friction_command PRIVATE tauguard_sim_scene yaml-cpp)
  target_compile_definitions(test_friction_command PRIVATE TAUGUARD_FRICTION_EXE="$<TARGET_FILE:tauguard-friction>")
  add_dependencies(test_friction_command tauguard-friction)
endif()
