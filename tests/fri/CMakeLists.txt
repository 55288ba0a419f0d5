# Suites of the FRI codec (hal/fri/), the FRI shim (hal/fri_shim/) and the fake KRC
# (host_sim/fri_krc/). Everything here runs in a few seconds: long runs are benchmarks.
tauguard_test(test_fri_codec test_fri_codec.cpp)
tauguard_test(test_fri_sequence test_fri_sequence.cpp)
foreach(t test_fri_codec test_fri_sequence)
  target_link_libraries(${t} PRIVATE tauguard_fri)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

if(TARGET tauguard_fri_shim)
  # The shim's processing (the detector is the LWR's fixed-point build: its models are
  # already compiled for the other suites, no new model sources here).
  tauguard_test(test_fri_shim_processor test_fri_shim_processor.cpp)
  target_link_libraries(test_fri_shim_processor PRIVATE tauguard_app_fri_shim)
  target_include_directories(test_fri_shim_processor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  tauguard_test(test_fri_shim_socket test_fri_shim_socket.cpp)
  target_link_libraries(test_fri_shim_socket PRIVATE tauguard_fri_shim)
  target_include_directories(test_fri_shim_socket PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

  # End to end: the fake KRC (host_sim/fri_krc/) against the shim's UDP server.
  if(TARGET tauguard_sim_fri_krc)
    tauguard_test(test_fri_end_to_end test_fri_end_to_end.cpp)
    target_link_libraries(test_fri_end_to_end PRIVATE tauguard_fri_shim tauguard_fri_shim_play tauguard_sim_fri_krc)
  endif()
endif()

# The libFuzzer target of the codec (clang; see the file for why a custom command).
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.cmake)

if(TARGET tauguard_fri_shim)
  # Every program has --help.
  add_test(NAME fri_shim_help COMMAND tauguard-fri-shim --help)
  set_tests_properties(fri_shim_help PROPERTIES PASS_REGULAR_EXPRESSION "--commanded-torque S")
  # --play with a file that cannot be read: the program stops before listening, naming it.
  add_test(NAME fri_shim_play_unreadable_file
           COMMAND ${CMAKE_COMMAND} -DSTATUS=2 "-DTEXT=no/such/trajectory.yaml"
                   "-DCOMMAND=$<TARGET_FILE:tauguard-fri-shim>|--port|0|--play|no/such/trajectory.yaml"
                   -P ${PROJECT_SOURCE_DIR}/tests/calibration/expect_exit_status.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})  # the default --play-robot, robots/lwr4.yaml
  if(TARGET tauguard-fake-krc)
    add_test(NAME fake_krc_help COMMAND tauguard-fake-krc --help)
    set_tests_properties(fake_krc_help PROPERTIES PASS_REGULAR_EXPRESSION "--real-time")
  endif()

  # The shim's cost per datagram (a benchmark command; the release build only).
  add_executable(bench_fri_shim bench_fri_shim.cpp)
  target_link_libraries(bench_fri_shim PRIVATE tauguard_fri_shim)
  target_include_directories(bench_fri_shim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(TAUGUARD_SANITIZE)
    set_target_properties(bench_fri_shim PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endif()
endif()
