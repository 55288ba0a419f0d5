# GoogleTest suites. Each suite is one executable; ctest runs them all.
# Debian's Python (not a user's pyenv): the browser and structure checks use its packages.
find_program(TAUGUARD_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_library(tauguard_test_support STATIC
  support/kdl_reference.cpp support/kdl_urdf.cpp support/random_arm.cpp support/model_eval.cpp support/robots.cpp
  support/test_files.cpp)
target_include_directories(tauguard_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# urdfdom for support/kdl_urdf.cpp, which reads a URDF into KDL without tauguard's importer.
target_link_libraries(tauguard_test_support PUBLIC tauguard_codegen PkgConfig::OROCOS_KDL GTest::gtest
                      PRIVATE PkgConfig::URDFDOM)
target_compile_definitions(tauguard_test_support PUBLIC TAUGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           TAUGUARD_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
                           TAUGUARD_GENERATED_ROBOTS_DIR="${TAUGUARD_GENERATED_ROBOTS_DIR}")

include(GoogleTest)
# A robot from outside robots/, first, so that the generator checks below include it.
add_subdirectory(robots)
function(tauguard_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tauguard_test_support GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# The rotor inertia on the motor side of the torque sensor (the two arms of robots/).
tauguard_test(test_rotor_inertia_split robots/test_rotor_inertia_split.cpp)
target_link_libraries(test_rotor_inertia_split PRIVATE tauguard_sim_scene tauguard_detector)
target_compile_definitions(test_rotor_inertia_split PRIVATE TAUGUARD_EXTRA_ROBOTS_DIR="${CMAKE_BINARY_DIR}/extra-robots")

tauguard_test(test_expr codegen/test_expr.cpp)
tauguard_test(test_robot_description codegen/test_robot_description.cpp)
tauguard_test(test_robot_tool codegen/test_robot_tool.cpp)
tauguard_test(test_urdf codegen/test_urdf.cpp)
tauguard_test(test_model_vs_kdl codegen/test_model_vs_kdl.cpp)
tauguard_test(test_base_parameters codegen/test_base_parameters.cpp)
tauguard_test(test_abs codegen/test_abs.cpp)
tauguard_test(test_model_band codegen/test_model_band.cpp)
tauguard_test(test_identified_model codegen/test_identified_model.cpp)
tauguard_test(test_fixed_point firmware/test_fixed_point.cpp)
target_link_libraries(test_fixed_point PRIVATE tauguard_fixed)
tauguard_test(test_trig firmware/test_trig.cpp)
target_link_libraries(test_trig PRIVATE tauguard_fixed)
tauguard_test(test_butterworth codegen/test_butterworth.cpp)
target_link_libraries(test_butterworth PRIVATE tauguard_filters)
target_include_directories(test_butterworth PRIVATE ${PROJECT_SOURCE_DIR}/firmware/generated)
# The filter tool's own drift check on every shipped design, as a user runs it.
foreach(spec IN LISTS TAUGUARD_FILTERS)
  tauguard_filter_arguments("${spec}" name args)
  add_test(NAME filter_check_${name} COMMAND $<TARGET_FILE:tauguard-filter> --check ${args}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# No floating point in the fixed-point runtime: this object fails to build if it uses any.
add_library(integer_only_check OBJECT firmware/integer_only_check.cpp)
target_link_libraries(integer_only_check PRIVATE tauguard_fixed)
target_compile_options(integer_only_check PRIVATE -mgeneral-regs-only)
add_dependencies(test_fixed_point integer_only_check)
# ... and the flag really rejects floating point.
add_test(NAME integer_only_flag_rejects_floating_point
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -mgeneral-regs-only -c
                 ${CMAKE_CURRENT_SOURCE_DIR}/firmware/uses_floating_point.cpp -o /dev/null)
set_tests_properties(integer_only_flag_rejects_floating_point PROPERTIES WILL_FAIL TRUE)

if(TARGET tauguard_models_double)
  # The Franka Emika Panda (robots/panda.yaml, robots/panda_detector.yaml) is a shipped robot:
  # its model is in tauguard_models_double/fixed like every robot's.
  tauguard_test(test_generated_models codegen/test_generated_models.cpp)
  target_link_libraries(test_generated_models PRIVATE tauguard_models_double)
  tauguard_test(test_panda_model codegen/test_panda_model.cpp)
  target_link_libraries(test_panda_model PRIVATE tauguard_models_double)
  tauguard_test(test_generated_drift codegen/test_generated_drift.cpp)
  tauguard_test(test_fixed_plan codegen/test_fixed_plan.cpp)
  target_link_libraries(test_fixed_plan PRIVATE tauguard_models_fixed)
  tauguard_test(test_generated_band codegen/test_generated_band.cpp)
  target_link_libraries(test_generated_band PRIVATE tauguard_models_double tauguard_models_fixed)
  tauguard_test(test_fixed_models codegen/test_fixed_models.cpp)
  target_link_libraries(test_fixed_models PRIVATE tauguard_models_double tauguard_models_fixed)
  if(TAUGUARD_SANITIZE)
    target_compile_definitions(test_fixed_models PRIVATE TAUGUARD_SANITIZED)
  endif()

  # The generator's own check, as a user runs it, on the build's generated files: they are
  # what the robots' files give now (a stale build tree fails).
  get_property(registered GLOBAL PROPERTY TAUGUARD_REGISTERED_ROBOTS)
  foreach(robot IN LISTS registered)
    get_property(detector_file GLOBAL PROPERTY TAUGUARD_ROBOT_${robot}_INPUT)
    add_test(NAME generator_check_${robot}
             COMMAND $<TARGET_FILE:tauguard-gen> --quiet --check --detector ${detector_file}
                     --out ${TAUGUARD_GENERATED_ROBOTS_DIR} --source-root ${CMAKE_SOURCE_DIR})
  endforeach()
  # The model band is part of the checked input: without it the LWR's files are stale.
  add_test(NAME generator_check_needs_model_band
           COMMAND $<TARGET_FILE:tauguard-gen> --quiet --check --robot robots/lwr4.yaml --no-model-band
                   --out ${TAUGUARD_GENERATED_ROBOTS_DIR} --source-root ${CMAKE_SOURCE_DIR}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(generator_check_needs_model_band PROPERTIES
                       PASS_REGULAR_EXPRESSION "lwr4_model.hpp is out of date with robots/lwr4.yaml;")
  # An identified parameter file is refused for another robot, naming the file and field.
  add_test(NAME generator_parameters_for_another_robot
           COMMAND $<TARGET_FILE:tauguard-gen> --quiet --robot robots/puma560.yaml
                   --parameters robots/identified/lwr4_identified.yaml
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(generator_parameters_for_another_robot PROPERTIES PASS_REGULAR_EXPRESSION
                       "robots/identified/lwr4_identified.yaml: robot: 'lwr4', but the description robots/puma560.yaml is 'puma560'")
  add_test(NAME generator_help_describes_model_band COMMAND $<TARGET_FILE:tauguard-gen> --help)
  set_tests_properties(generator_help_describes_model_band PROPERTIES PASS_REGULAR_EXPRESSION "--model-band FILE")

  # A published URDF as a user brings it (robots/ur5e.urdf, Universal Robots' UR5e): a
  # shipped robot (robots/ur5e_detector.yaml), so the build generates it like the others;
  # the test compiles its model and checks it against KDL.
  tauguard_test(test_generated_urdf codegen/test_generated_urdf.cpp)
  target_link_libraries(test_generated_urdf PRIVATE tauguard_models_double tauguard_models_fixed)

  add_executable(bench_model benchmarks/bench_model.cpp)
  target_link_libraries(bench_model PRIVATE tauguard_test_support tauguard_models_double tauguard_models_fixed
                        benchmark::benchmark)
  add_executable(fixed_accuracy benchmarks/fixed_accuracy.cpp)
  target_link_libraries(fixed_accuracy PRIVATE tauguard_test_support tauguard_models_double tauguard_models_fixed)
endif()

# The detector (firmware/detector/).
if(TARGET tauguard_models_double)
  foreach(suite observer families decision twin defaults signals stages sigmoid)
    tauguard_test(test_detector_${suite} firmware/test_detector_${suite}.cpp)
    target_link_libraries(test_detector_${suite} PRIVATE tauguard_detector)
  endforeach()
  target_link_libraries(test_detector_signals PRIVATE tauguard_filters)
  add_executable(bench_detector benchmarks/bench_detector.cpp)
  target_link_libraries(bench_detector PRIVATE tauguard_test_support tauguard_detector benchmark::benchmark)
  # bench_step_<robot>: the host time per step of one robot of the registry, and its MCU replay
  # recording (toolchain/scaling.sh). Built only when asked, over that robot's generated
  # model alone (not tauguard_models_double/fixed, which hold every robot's), so that a
  # build with many -DTAUGUARD_EXTRA_ROBOTS compiles only the robots it measures; the fixed
  # model with the flags of tauguard_models_fixed.
  # The replay writer's sources once for all of them (tauguard_replay_file links every model).
  add_library(bench_step_replay OBJECT EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/formats/replay/replay_file.cpp
              ${PROJECT_SOURCE_DIR}/formats/replay/output_fields.cpp)
  target_link_libraries(bench_step_replay PRIVATE tauguard_robot_headers tauguard_fixed tauguard_include_root)
  get_property(bench_robots GLOBAL PROPERTY TAUGUARD_REGISTERED_ROBOTS)
  foreach(robot IN LISTS bench_robots)
    set(dir ${TAUGUARD_GENERATED_ROBOTS_DIR}/${robot})
    # bench_step_<robot>: fixed point and double; bench_step_fixed_<robot>: fixed point only.
    foreach(variant double fixed)
      if(variant STREQUAL "double")
        set(target bench_step_${robot})
        set(sources ${dir}/${robot}_model.cpp ${dir}/${robot}_model_fx.cpp)
        set(with_double 1)
      else()
        set(target bench_step_fixed_${robot})
        set(sources ${dir}/${robot}_model_fx.cpp)
        set(with_double 0)
      endif()
      add_executable(${target} EXCLUDE_FROM_ALL benchmarks/bench_step.cpp ${sources} $<TARGET_OBJECTS:bench_step_replay>)
      set_source_files_properties(${dir}/${robot}_model_fx.cpp TARGET_DIRECTORY ${target} PROPERTIES
                                  COMPILE_OPTIONS "-O2;-mgeneral-regs-only")
      target_link_libraries(${target} PRIVATE tauguard_robot_headers tauguard_fixed tauguard_include_root
                            tauguard_test_support tauguard_robot_urdf)
      add_dependencies(${target} bench_step_replay)
      target_compile_definitions(${target} PRIVATE TAUGUARD_BENCH_ROBOT=${robot} TAUGUARD_BENCH_DOUBLE=${with_double}
                                 TAUGUARD_BENCH_ROBOT_HEADER="${robot}/${robot}_detector.hpp")
      add_dependencies(${target} tauguard_robot_${robot}_files)
    endforeach()
  endforeach()

  # The fixed-point detector of every shipped robot (and the shipped defaults): built with
  # -mgeneral-regs-only (no floating point), -fno-exceptions and -fno-rtti, and its object
  # checked for heap, exception, RTTI and stdio symbols. The positive control shows the
  # symbol check can fail.
  add_library(detector_integer_only OBJECT firmware/detector_integer_only.cpp)
  target_link_libraries(detector_integer_only PRIVATE tauguard_detector)
  # Without sanitizers even in the asan build: the check is about the firmware's own code,
  # not the sanitizer runtime's hooks.
  target_compile_options(detector_integer_only PRIVATE -mgeneral-regs-only -fno-exceptions -fno-rtti
                         -fno-sanitize=all)
  add_library(detector_uses_heap OBJECT firmware/uses_heap.cpp)
  add_test(NAME firmware_detector_has_no_heap_exceptions_rtti_stdio
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJECT=$<TARGET_OBJECTS:detector_integer_only>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/firmware/check_firmware_symbols.cmake)
  add_test(NAME firmware_symbol_check_detects_heap
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJECT=$<TARGET_OBJECTS:detector_uses_heap>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/firmware/check_firmware_symbols.cmake)
  set_tests_properties(firmware_symbol_check_detects_heap PROPERTIES WILL_FAIL TRUE)
  add_dependencies(test_detector_decision detector_integer_only detector_uses_heap)
endif()

# The firmware never includes the HAL (docs/can-protocol.md, hal/README.md); the fixture
# that does is refused (the positive control).
add_test(NAME firmware_includes_no_hal
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/firmware -DHAL=${PROJECT_SOURCE_DIR}/hal
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/firmware/check_no_hal_includes.cmake)
add_test(NAME firmware_hal_include_check_detects_a_backend
         COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/firmware/hal_include_fixture
                 -DHAL=${PROJECT_SOURCE_DIR}/hal -P ${CMAKE_CURRENT_SOURCE_DIR}/firmware/check_no_hal_includes.cmake)
set_tests_properties(firmware_hal_include_check_detects_a_backend PROPERTIES WILL_FAIL TRUE)

# formats/: the shared file formats.
add_subdirectory(formats)

# host_sim/: plant, motion, contacts, scenes (one file per room).
add_subdirectory(host_sim)

# calibration/: logs, fits and the trajectory metric.
add_subdirectory(calibration)

# hal/fri/, hal/fri_shim/ and host_sim/fri_krc/: the LWR's FRI (docs/fri-shim.md).
if(TARGET tauguard_fri)
  add_subdirectory(fri)
endif()

# The main job's work (toolchain/ch5-lwr.sh): its page in a browser, its plots and its fit.
add_subdirectory(report)

# The structure: includes down the floors, the FRI shim's link line.
add_subdirectory(structure)

# identification/: base parameters and friction from data.
add_subdirectory(identification)
add_subdirectory(hal)  # CAN joint-module protocol, SocketCAN, in-process bus (docs/can-protocol.md)
add_subdirectory(mcu)  # Cortex-M images under QEMU, bit-exact with the host (docs/mcu.md)
add_subdirectory(package)  # cmake --install and the out-of-tree example image (docs/package.md)

# The scaling benchmark's random arms as files (toolchain/scaling.sh, docs/results/scaling.md):
# a robot outside the repository of N joints, drawn from a seed.
add_executable(make_random_arm benchmarks/make_random_arm.cpp)
target_link_libraries(make_random_arm PRIVATE tauguard_test_support tauguard_detector_file)
tauguard_help_test(make_random_arm)  # apps/CMakeLists.txt

# Benchmarks measure the release build: the sanitizer build compiles them only when asked
# (it is CI's longest step).
if(TAUGUARD_SANITIZE)
  foreach(bench bench_model fixed_accuracy bench_detector)
    if(TARGET ${bench})
      set_target_properties(${bench} PROPERTIES EXCLUDE_FROM_ALL TRUE)
    endif()
  endforeach()
endif()
