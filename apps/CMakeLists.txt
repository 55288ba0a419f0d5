# apps/: the programs, one folder each. Every executable lands in <build>/bin/; a program's
# option parsing and command body live beside its main() (in a small library where tests
# drive them without a process).
# The command line every program parses through (CLI11, common/command_line.hpp).
add_library(tauguard_command_line STATIC common/command_line.cpp)
target_link_libraries(tauguard_command_line PUBLIC tauguard_include_root CLI11::CLI11)

# Every program answers --help with its usage and exit status 0 (a user's first command):
# ctest <program>_help_exits_zero, for the programs here and the test tree's own (tests/).
# The output ends with the exit status, so that the regular expression checks both. The
# usage line starts a line, not necessarily the output: in the asan build LeakSanitizer
# prints its suppressions (GiNaC's CLN, toolchain/sanitizers/lsan.supp) first.
function(tauguard_help_test name)
  add_test(NAME ${name}_help_exits_zero COMMAND sh -c "\"$0\" --help 2>&1; echo \"exit status $?\"" $<TARGET_FILE:${name}>)
  set_tests_properties(${name}_help_exits_zero PROPERTIES PASS_REGULAR_EXPRESSION "(^|\n)[Uu]sage: ${name} .*exit status 0\n$")
endfunction()

function(tauguard_program name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  target_link_libraries(${name} PRIVATE tauguard_include_root tauguard_command_line)
  tauguard_help_test(${name})
endfunction()

# codegen: the model generator and the filter designer.
tauguard_program(tauguard-gen tauguard-gen/tauguard_gen.cpp)
target_link_libraries(tauguard-gen PRIVATE tauguard_codegen)
tauguard_program(tauguard-filter tauguard-filter/tauguard_filter.cpp)
target_link_libraries(tauguard-filter PRIVATE tauguard_filters)

if(TARGET tauguard_sim_scene)
  tauguard_program(tauguard-sim tauguard-sim/tauguard_sim.cpp)
  target_link_libraries(tauguard-sim PRIVATE tauguard_sim_scene)
endif()

# calibration: the threshold fit (its tables in report.cpp), the model-based band's B_Q, the
# trajectory metric.
add_library(tauguard_app_calibrate STATIC tauguard-calibrate/report.cpp)
target_link_libraries(tauguard_app_calibrate PUBLIC tauguard_cal_fit)
tauguard_program(tauguard-calibrate tauguard-calibrate/tauguard_calibrate.cpp)
target_link_libraries(tauguard-calibrate PRIVATE tauguard_app_calibrate)

add_library(tauguard_app_band STATIC tauguard-band/band_options.cpp tauguard-band/band_command.cpp)
target_link_libraries(tauguard_app_band PUBLIC tauguard_cal_band tauguard_command_line)
target_include_directories(tauguard_app_band PRIVATE ${PROJECT_SOURCE_DIR}/firmware/generated)
tauguard_program(tauguard-band tauguard-band/tauguard_band.cpp)
target_link_libraries(tauguard-band PRIVATE tauguard_app_band)

add_library(tauguard_app_em STATIC tauguard-em/em_options.cpp tauguard-em/em_command.cpp)
target_link_libraries(tauguard_app_em PUBLIC tauguard_cal_metric tauguard_command_line)
tauguard_program(tauguard-em tauguard-em/tauguard_em.cpp)
target_link_libraries(tauguard-em PRIVATE tauguard_app_em)

# identification: base parameters, excitation trajectories, friction sweeps, the validation
# against the truth of simulated data (docs/identification.md).
if(TARGET tauguard_identification)
  add_library(tauguard_app_identify STATIC tauguard-identify/identify_options.cpp)
  target_link_libraries(tauguard_app_identify PUBLIC tauguard_identification tauguard_command_line)
  tauguard_program(tauguard-identify tauguard-identify/tauguard_identify.cpp)
  target_link_libraries(tauguard-identify PRIVATE tauguard_app_identify)
  tauguard_program(tauguard-excitation tauguard-excitation/tauguard_excitation.cpp)
  target_link_libraries(tauguard-excitation PRIVATE tauguard_identification_excitation)
  tauguard_program(tauguard-friction tauguard-friction/tauguard_friction.cpp)
  target_link_libraries(tauguard-friction PRIVATE tauguard_identification)
  # The robot description (its friction, LuGre included, is the truth) and the parameter
  # file reader (formats/robot/identified_parameters).
  tauguard_program(tauguard-identify-validate tauguard-identify-validate/tauguard_identify_validate.cpp)
  target_link_libraries(tauguard-identify-validate PRIVATE tauguard_identification tauguard_robot_urdf)
endif()

# The LWR's FRI: the shim (a Linux program: it links neither GiNaC nor urdfdom, ctest
# fri_shim_links_no_cas_or_urdf) and the fake KRC that plays the simulated robot to it.
if(TARGET tauguard_fri_shim)
  add_library(tauguard_app_fri_shim STATIC tauguard-fri-shim/shim_options.cpp)
  target_link_libraries(tauguard_app_fri_shim PUBLIC tauguard_fri_shim tauguard_command_line)
  tauguard_program(tauguard-fri-shim tauguard-fri-shim/fri_shim.cpp)
  target_link_libraries(tauguard-fri-shim PRIVATE tauguard_app_fri_shim tauguard_fri_shim_play)
endif()
if(TARGET tauguard_sim_fri_krc)
  tauguard_program(tauguard-fake-krc tauguard-fake-krc/tauguard_fake_krc.cpp)
  target_link_libraries(tauguard-fake-krc PRIVATE tauguard_sim_fri_krc)
  target_compile_definitions(tauguard-fake-krc PRIVATE TAUGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The Cortex-M tooling's host halves (docs/mcu.md): the worst-case stack from the call
# graph, the recorder of a scene's detector inputs and outputs, the compare of an image's
# outputs, a corrupter for the compare's own test, the instruction counts.
tauguard_program(tauguard-mcu-stack tauguard-mcu-stack/stack_bound.cpp tauguard-mcu-stack/stack_graph.cpp
                 tauguard-mcu-stack/stack_worst_path.cpp tauguard-mcu-stack/callgraph_ci.cpp
                 tauguard-mcu-stack/disassembly_frames.cpp)
if(TARGET tauguard_sim_scene)
  tauguard_program(tauguard-mcu-record tauguard-mcu-record/record_scene.cpp)
  target_link_libraries(tauguard-mcu-record PRIVATE tauguard_replay_file tauguard_sim_scene tauguard_log)
endif()
if(TARGET tauguard_replay_file)
  foreach(tool compare:compare_outputs corrupt:corrupt_output icount:icount_stats)
    string(REPLACE ":" ";" parts ${tool})
    list(GET parts 0 name)
    list(GET parts 1 source)
    tauguard_program(tauguard-mcu-${name} tauguard-mcu-${name}/${source}.cpp)
    target_link_libraries(tauguard-mcu-${name} PRIVATE tauguard_replay_file)
  endforeach()
endif()
