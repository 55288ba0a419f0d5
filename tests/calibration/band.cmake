# tests of calibration/band/: the model-based band measured (docs/calibration.md, "The
# model-based band"): the filter error against the frequency response, the constant-velocity
# case, the noise model, the written file read back by codegen's loader, bad input, and
# tauguard-gen accepting the written file.
list(JOIN TAUGUARD_FILTERS "|" band_filter_spec)  # "|": a ";" would split the definition
tauguard_test(test_calibration_band test_band_filter_error.cpp test_band_q_errors.cpp test_band_command.cpp)
target_link_libraries(test_calibration_band PRIVATE tauguard_app_band tauguard_filters)
target_compile_definitions(test_calibration_band PRIVATE "TAUGUARD_FILTERS_SPEC=\"${band_filter_spec}\"")

# The program as a user runs it.
add_test(NAME band_help COMMAND $<TARGET_FILE:tauguard-band> --help)
set_tests_properties(band_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: tauguard-band --robot FILE --trajectory FILE")
foreach(bad
    "missing_trajectory|no/such/trajectory.yaml|--trajectory|no/such/trajectory.yaml"
    "unknown_filter|--filter: unknown filter 'butterworth9_1hz'|--trajectory|host_sim/trajectories/ch3_lwr_trajectory1.yaml|--filter|butterworth9_1hz"
    "negative_noise|--noise-sigma: must be >= 0, got -1e-5|--trajectory|host_sim/trajectories/ch3_lwr_trajectory1.yaml|--noise-sigma|-1e-5")
  string(REPLACE "|" ";" parts "${bad}")
  list(POP_FRONT parts name text)
  list(JOIN parts "|" rest)
  add_test(NAME band_${name}_exits_2
           COMMAND ${CMAKE_COMMAND} -DSTATUS=2 "-DTEXT=${text}"
                   "-DCOMMAND=$<TARGET_FILE:tauguard-band>|--robot|robots/lwr4.yaml|${rest}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_status.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# A band file written by tauguard-band, then given to tauguard-gen (which derives and emits
# the model with it; into the build tree, never firmware/generated).
set(band_out ${CMAKE_CURRENT_BINARY_DIR}/band_puma560_model_band.yaml)
add_test(NAME band_writes_file
         COMMAND $<TARGET_FILE:tauguard-band> --robot robots/puma560.yaml
                 --trajectory host_sim/trajectories/ch5_puma_table5_1.yaml --filter butterworth5_20hz_333hz
                 --encoder-counts 1048576 --out ${band_out}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(band_writes_file PROPERTIES FIXTURES_SETUP band_file
                     PASS_REGULAR_EXPRESSION "wrote .*band_puma560_model_band.yaml")
add_test(NAME band_file_accepted_by_generator
         COMMAND $<TARGET_FILE:tauguard-gen> --quiet --robot robots/puma560.yaml --model-band ${band_out}
                 --out ${CMAKE_CURRENT_BINARY_DIR}/band_generated
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(band_file_accepted_by_generator PROPERTIES FIXTURES_REQUIRED band_file)
