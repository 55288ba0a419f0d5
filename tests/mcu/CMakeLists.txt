# Issue 8: the Cortex-M images under QEMU, bit-exact with the host build (docs/mcu.md).
#
# The images are a separate CMake project (toolchain/mcu/, cross-compiled with the toolchain
# files of toolchain/cmake/), built here as one ExternalProject per core so that a host build
# has them and ctest runs them; the host halves (recorder, compare, instruction counts) are
# ordinary host programs. Only in the plain build: the sanitizer build would build the same
# images a second time and its instrumentation says nothing about them.

# ---- tauguard-mcu-stack: the worst-case stack from the call graph ------------------------
# A host program over text files (apps/tauguard-mcu-stack/): checked on its fixtures
# (tests/mcu/stack/, tiny hand-written -fcallgraph-info files) in both builds, the sanitizer
# one included.
set(stack_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/stack)
# Each test's output ends with the tool's exit status, so that the expected text and the
# status are checked together (PASS_REGULAR_EXPRESSION alone ignores the status).
function(mcu_stack_test name expected)
  add_test(NAME mcu_stack_${name} COMMAND sh -c "\"$0\" \"$@\" 2>&1; echo \"exit status $?\"" $<TARGET_FILE:tauguard-mcu-stack> ${ARGN})
  set_tests_properties(mcu_stack_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
endfunction()
# a -> b -> c and a -> d -> lib, a -> c; frames a 16, b 24, c 40 (dynamic,bounded), d 8:
# with lib 32 the deepest chain is a b c, 16 + 24 + 40 = 80; with lib 100, a d lib = 124.
mcu_stack_test(known_bound "from void a\\(\\): 80 bytes\n.*\n +16 +16  compiler +void a\\(\\).*\n +24 +40  compiler +void b\\(\\).*\n +40 +80  compiler +void c\\(\\).*dynamic,bounded.*assumed \\(--assume\\): 1 \\(lib 32\\).*exit status 0"
               --root a --exception none --assume lib=32 ${stack_fixtures}/known_bound.ci)
mcu_stack_test(known_bound_through_assumed "from void a\\(\\): 124 bytes\n.*\n +16 +16  compiler +void a\\(\\).*\n +8 +24  compiler +void d\\(\\).*\n +100 +124  assumed +lib.*exit status 0"
               --root a --exception none --assume lib=100 ${stack_fixtures}/known_bound.ci)
mcu_stack_test(refuses_unknown_callee "refused, no bound: no frame for lib \\(path a -> d -> lib\\).*exit status 1"
               --root a --exception none ${stack_fixtures}/known_bound.ci)
mcu_stack_test(refuses_recursion "refused, no bound: recursion: a -> b -> a.*exit status 1"
               --root a --exception none ${stack_fixtures}/recursion.ci)
mcu_stack_test(refuses_indirect_call "refused, no bound: indirect call in a at indirect.cpp:1:30.*exit status 1"
               --root a --exception none ${stack_fixtures}/indirect.ci)
mcu_stack_test(refuses_dynamic_frame "refused, no bound: unbounded frame in a: a dynamic stack allocation.*exit status 1"
               --root a --exception none ${stack_fixtures}/dynamic.ci)
# Frames from a disassembly (stack/library.dis, objdump's format): lib_a pushes 12, subtracts
# 20 and pushes two d registers (48), calls lib_b (16 + 256 = 272) and tail-calls lib_c (8),
# which falls through into lib_d (400): a lib_a lib_c lib_d = 8 + 48 + 8 + 400 = 464.
mcu_stack_test(disassembly_bound "from void a\\(\\): 464 bytes\n.*\n +8 +8  compiler +void a\\(\\).*\n +48 +56  disassembly lib_a .*\n +8 +64  disassembly lib_c .*\n +400 +464  disassembly lib_d .*from the disassembly: 4 \\(lib_a 48, lib_b 272, lib_c 8, lib_d 400\\).*exit status 0"
               --root a --exception none --disassembly ${stack_fixtures}/library.dis ${stack_fixtures}/calls_library.ci)
# g's .ci lists no call, but the linked code calls lib_d: the call is added, 8 + 400.
mcu_stack_test(adds_calls_seen_only_in_disassembly "from void g\\(\\): 408 bytes.*do not list \\(added\\): 1; g -> lib_d.*exit status 0"
               --root g --exception none --disassembly ${stack_fixtures}/library.dis ${stack_fixtures}/calls_library.ci)
# h's .ci lists lib_gone, which the image does not contain (a library call GCC planned and
# removed): dropped and listed, h's own 16 bytes remain. Without the image the same call is
# refused.
mcu_stack_test(drops_calls_the_image_does_not_contain "from void h\\(\\): 16 bytes.*does not contain \\(dropped\\): 1; h -> lib_gone\n.*exit status 0"
               --root h --exception none --disassembly ${stack_fixtures}/library.dis ${stack_fixtures}/calls_library.ci)
mcu_stack_test(refuses_unknown_callee_without_the_image "refused, no bound: no frame for lib_gone \\(path h -> lib_gone\\).*exit status 1"
               --root h --exception none ${stack_fixtures}/calls_library.ci)
mcu_stack_test(refuses_indirect_call_in_disassembly "refused, no bound: indirect call in lib_e at 316: blx r3.*exit status 1"
               --root e --exception none --disassembly ${stack_fixtures}/library.dis ${stack_fixtures}/calls_library.ci)
mcu_stack_test(refuses_unbounded_sp_in_disassembly "refused, no bound: unbounded frame in lib_f: .*sub.w sp, sp, r2.*exit status 1"
               --root f --exception none --disassembly ${stack_fixtures}/library.dis ${stack_fixtures}/calls_library.ci)
mcu_stack_test(refuses_unknown_external "refused, no bound: no frame for ext \\(path a -> ext\\).*exit status 1"
               --root a --exception none ${stack_fixtures}/unknown.ci)

if(TAUGUARD_SANITIZE)
  return()
endif()

find_program(TAUGUARD_ARM_GXX arm-none-eabi-g++)
find_program(TAUGUARD_QEMU_ARM qemu-system-arm)
if(NOT TAUGUARD_ARM_GXX OR NOT TAUGUARD_QEMU_ARM OR NOT EXISTS "${TAUGUARD_ARM_GXX}" OR NOT EXISTS "${TAUGUARD_QEMU_ARM}"
   OR NOT TARGET tauguard_sim_scene OR NOT TARGET tauguard_log)
  # A clear skip instead of a silent absence (install-deps installs both, so CI runs them).
  add_test(NAME mcu_toolchain_present
           COMMAND ${CMAKE_COMMAND} -E echo
                   "SKIPPED: arm-none-eabi-g++ (${TAUGUARD_ARM_GXX}) or qemu-system-arm (${TAUGUARD_QEMU_ARM}) or host_sim's scene/log libraries missing; bash toolchain/install-deps.sh installs the Debian packages gcc-arm-none-eabi, libnewlib-arm-none-eabi, libstdc++-arm-none-eabi-newlib and qemu-system-arm")
  set_tests_properties(mcu_toolchain_present PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
  return()
endif()

# The host programs (recorder, compare, corrupt, instruction counts) are apps/tauguard-mcu-*.

# ---- the images -------------------------------------------------------------------------
include(ExternalProject)
set(mcu_cores m3 m4f m7)
set(mcu_board_m3 mps2-an385)
set(mcu_board_m4f mps2-an386)
set(mcu_board_m7 mps2-an500)
foreach(core IN LISTS mcu_cores)
  set(dir ${CMAKE_BINARY_DIR}/mcu/${core})
  # BUILD_ALWAYS: the inner build decides what is stale (the firmware sources are not
  # visible to the outer one). One job inside: the outer build already runs the three
  # images side by side, and the generated model is one long translation unit each.
  ExternalProject_Add(mcu_image_${core}
    SOURCE_DIR ${PROJECT_SOURCE_DIR}/toolchain/mcu
    BINARY_DIR ${dir}
    CMAKE_GENERATOR Ninja
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/toolchain/cmake/cortex-${core}.cmake
               -DCMAKE_BUILD_TYPE=Release -DTAUGUARD_GENERATED_ROBOTS_DIR=${TAUGUARD_GENERATED_ROBOTS_DIR}
    DEPENDS tauguard_robot_lwr4_files
    BUILD_COMMAND ${CMAKE_COMMAND} --build ${dir} -- -j1
    BUILD_ALWAYS TRUE
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${dir}/tauguard-replay.elf ${dir}/tauguard-replay-stages.elf ${dir}/tauguard-replay-calibrated.elf)
  set(mcu_image_${core} ${dir}/tauguard-replay.elf)
  set(mcu_stages_image_${core} ${dir}/tauguard-replay-stages.elf)
  set(mcu_calibrated_image_${core} ${dir}/tauguard-replay-calibrated.elf)
endforeach()

# ---- tests ------------------------------------------------------------------------------
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${work})
set(run_qemu ${PROJECT_SOURCE_DIR}/toolchain/mcu/run-qemu.sh)
set(replay_compare ${PROJECT_SOURCE_DIR}/toolchain/mcu/replay-compare.sh)

# Every image passes the symbol and instruction check (it also runs after each link).
foreach(core IN LISTS mcu_cores)
  add_test(NAME mcu_image_${core}_has_no_heap_exceptions_rtti_float
           COMMAND ${CMAKE_COMMAND} -DNM=arm-none-eabi-nm -DOBJDUMP=arm-none-eabi-objdump -DIMAGE=${mcu_image_${core}}
                   -P ${PROJECT_SOURCE_DIR}/toolchain/mcu/check_image.cmake)
endforeach()
# ... and both checks can fail: an object that allocates breaks the link, one that needs a
# floating-point helper fails the image check (tests/mcu/bad/).
add_test(NAME mcu_link_rejects_heap
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR}/mcu/m3 --target tauguard-bad-heap)
set_tests_properties(mcu_link_rejects_heap PROPERTIES PASS_REGULAR_EXPRESSION "undefined reference to `__wrap_(malloc|_Zna?j)")
# On the M7, whose FPU has double precision: no instruction converts to a 64-bit integer.
add_test(NAME mcu_image_check_rejects_float_helper
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR}/mcu/m7 --target tauguard-bad-float)
set_tests_properties(mcu_image_check_rejects_float_helper PROPERTIES PASS_REGULAR_EXPRESSION "float: __aeabi_d2lz")
# Two builds in one build directory at once would race on its ninja state.
set_tests_properties(mcu_link_rejects_heap PROPERTIES RESOURCE_LOCK mcu_build_m3)
set_tests_properties(mcu_image_check_rejects_float_helper PROPERTIES RESOURCE_LOCK mcu_build_m7)

# The recordings: the main job's scene whole (ch5-lwr, 161 s at 3 ms), and the first 3 s
# of ch4-lwr (1 kHz) with every family on every joint, the widest test of the step.
add_test(NAME mcu_record_ch5_lwr
         COMMAND tauguard-mcu-record host_sim/scenes/ch5-lwr.yaml ${work}/ch5-lwr.tgin ${work}/ch5-lwr.expected.tgout
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(mcu_record_ch5_lwr PROPERTIES FIXTURES_SETUP mcu_ch5)
add_test(NAME mcu_record_ch4_lwr_short_all_families
         COMMAND tauguard-mcu-record host_sim/scenes/ch4-lwr.yaml ${work}/ch4-short.tgin ${work}/ch4-short.expected.tgout
                 --duration 3 --all-families
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(mcu_record_ch4_lwr_short_all_families PROPERTIES FIXTURES_SETUP mcu_ch4_short)
add_test(NAME mcu_record_help COMMAND tauguard-mcu-record --help)
set_tests_properties(mcu_record_help PROPERTIES PASS_REGULAR_EXPRESSION "detector tap")
# A recording of another robot (the PUMA's six joints) is refused by the LWR's image: the
# header's joint count and Config layout are not the image's (exit status 4).
add_test(NAME mcu_record_puma_short
         COMMAND tauguard-mcu-record host_sim/scenes/ch5-puma.yaml ${work}/puma.tgin ${work}/puma.tgout --duration 0.05
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(mcu_record_puma_short PROPERTIES FIXTURES_SETUP mcu_puma_short PASS_REGULAR_EXPRESSION "recorded ch5-puma: 5[01] cycles")
add_test(NAME mcu_image_refuses_another_robots_recording
         COMMAND sh -c "bash \"$0\" \"$@\"; echo \"exit status $?\"" ${run_qemu} ${mcu_board_m4f} ${mcu_image_m4f}
                 ${work}/puma.tgin ${work}/puma.m4f.tgout)
set_tests_properties(mcu_image_refuses_another_robots_recording PROPERTIES FIXTURES_REQUIRED mcu_puma_short
                     PASS_REGULAR_EXPRESSION "not a replay input of this build.*exit status 4")

# An image for a robot that exists only in the build tree (tests/robots/: the two-joint test
# arm, added with tauguard_add_robot), on the M4F: its detector bit-exact with the host's on
# the arm's push scene, with no file of the repository naming the robot.
set(arm2_dir ${CMAKE_BINARY_DIR}/mcu/m4f-test_arm2)
ExternalProject_Add(mcu_image_m4f_test_arm2
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/toolchain/mcu
  BINARY_DIR ${arm2_dir}
  CMAKE_GENERATOR Ninja
  CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/toolchain/cmake/cortex-m4f.cmake
             -DCMAKE_BUILD_TYPE=Release -DTAUGUARD_GENERATED_ROBOTS_DIR=${TAUGUARD_GENERATED_ROBOTS_DIR}
             -DTAUGUARD_MCU_ROBOT=test_arm2
  DEPENDS tauguard_robot_test_arm2_files
  BUILD_COMMAND ${CMAKE_COMMAND} --build ${arm2_dir} --target tauguard-replay -- -j1
  BUILD_ALWAYS TRUE
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS ${arm2_dir}/tauguard-replay.elf)
add_test(NAME mcu_record_test_arm2
         COMMAND tauguard-mcu-record ${CMAKE_BINARY_DIR}/extra-robots/test_arm2/test_arm2_push.yaml ${work}/arm2.tgin
                 ${work}/arm2.expected.tgout --all-families --without velocity --without velocity_sensor)
set_tests_properties(mcu_record_test_arm2 PROPERTIES FIXTURES_SETUP mcu_arm2 PASS_REGULAR_EXPRESSION "recorded test-arm2-push: 10000 cycles")
add_test(NAME mcu_bitexact_test_arm2_m4f
         COMMAND bash ${replay_compare} $<TARGET_FILE:tauguard-mcu-compare> ${mcu_board_m4f} ${arm2_dir}/tauguard-replay.elf
                 ${work}/arm2.tgin ${work}/arm2.expected.tgout ${work}/arm2.m4f.tgout)
set_tests_properties(mcu_bitexact_test_arm2_m4f PROPERTIES FIXTURES_REQUIRED mcu_arm2 PASS_REGULAR_EXPRESSION "bit-exact: 10000 cycles")
# The same with a tool held for the run: the payload in the recorded Config, its regressors
# (observer and model-based) on the image.
add_test(NAME mcu_record_test_arm2_tool
         COMMAND tauguard-mcu-record ${CMAKE_BINARY_DIR}/extra-robots/test_arm2/test_arm2_push_tool.yaml ${work}/arm2-tool.tgin
                 ${work}/arm2-tool.expected.tgout --all-families --without velocity --without velocity_sensor --duration 3)
set_tests_properties(mcu_record_test_arm2_tool PROPERTIES FIXTURES_SETUP mcu_arm2_tool
                     PASS_REGULAR_EXPRESSION "recorded test-arm2-push-tool: 3000 cycles")
add_test(NAME mcu_bitexact_test_arm2_tool_m4f
         COMMAND bash ${replay_compare} $<TARGET_FILE:tauguard-mcu-compare> ${mcu_board_m4f} ${arm2_dir}/tauguard-replay.elf
                 ${work}/arm2-tool.tgin ${work}/arm2-tool.expected.tgout ${work}/arm2-tool.m4f.tgout)
set_tests_properties(mcu_bitexact_test_arm2_tool_m4f PROPERTIES FIXTURES_REQUIRED mcu_arm2_tool
                     PASS_REGULAR_EXPRESSION "bit-exact: 3000 cycles")

# Bit-exact: ch5-lwr whole on the M4F; the short all-family ch4-lwr on every core.
add_test(NAME mcu_bitexact_ch5_lwr_m4f
         COMMAND bash ${replay_compare} $<TARGET_FILE:tauguard-mcu-compare> ${mcu_board_m4f} ${mcu_image_m4f}
                 ${work}/ch5-lwr.tgin ${work}/ch5-lwr.expected.tgout ${work}/ch5-lwr.m4f.tgout)
set_tests_properties(mcu_bitexact_ch5_lwr_m4f PROPERTIES FIXTURES_REQUIRED mcu_ch5 PASS_REGULAR_EXPRESSION "bit-exact: 53[0-9]+ cycles")
foreach(core IN LISTS mcu_cores)
  add_test(NAME mcu_bitexact_ch4_lwr_short_all_families_${core}
           COMMAND bash ${replay_compare} $<TARGET_FILE:tauguard-mcu-compare> ${mcu_board_${core}} ${mcu_image_${core}}
                   ${work}/ch4-short.tgin ${work}/ch4-short.expected.tgout ${work}/ch4-short.${core}.tgout)
  set_tests_properties(mcu_bitexact_ch4_lwr_short_all_families_${core} PROPERTIES FIXTURES_REQUIRED mcu_ch4_short
                       FIXTURES_SETUP mcu_stack_log_${core})
endforeach()

# The worst-case stack from the call graph (tauguard-mcu-stack) bounds what each image
# measured on the all-family run above (its log: "stack used N of M bytes"); no QEMU run of
# its own. The exception entry pushes the FP extended frame where there is an FPU.
set(mcu_exception_frame_m3 36)
set(mcu_exception_frame_m4f 108)
set(mcu_exception_frame_m7 108)
foreach(core IN LISTS mcu_cores)
  add_test(NAME mcu_stack_bound_${core}_covers_measured
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stack_bound_vs_measured.sh $<TARGET_FILE:tauguard-mcu-stack>
                   ${CMAKE_BINARY_DIR}/mcu/${core} ${mcu_exception_frame_${core}} ${work}/ch4-short.${core}.tgout.log)
  set_tests_properties(mcu_stack_bound_${core}_covers_measured PROPERTIES FIXTURES_REQUIRED mcu_stack_log_${core})
endforeach()

# The calibrated image (its Config in flash, from robots/calibrations/lwr4.yaml): bit-exact
# with host_sim on the scene configured the same way, on every core; its Config is
# read-only data; and it refuses a recording made with another configuration (exit 8).
add_test(NAME mcu_record_calibrated_lwr
         COMMAND tauguard-mcu-record host_sim/scenes/mcu-calibrated-lwr.yaml ${work}/calibrated.tgin
                 ${work}/calibrated.expected.tgout
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(mcu_record_calibrated_lwr PROPERTIES FIXTURES_SETUP mcu_calibrated)
foreach(core IN LISTS mcu_cores)
  add_test(NAME mcu_bitexact_calibrated_lwr_${core}
           COMMAND bash ${replay_compare} $<TARGET_FILE:tauguard-mcu-compare> ${mcu_board_${core}}
                   ${mcu_calibrated_image_${core}} ${work}/calibrated.tgin ${work}/calibrated.expected.tgout
                   ${work}/calibrated.${core}.tgout)
  set_tests_properties(mcu_bitexact_calibrated_lwr_${core} PROPERTIES FIXTURES_REQUIRED mcu_calibrated
                       PASS_REGULAR_EXPRESSION "bit-exact: [0-9]+ cycles")
endforeach()
# In flash: its address below the boards' RAM at 0x20000000 (toolchain/mcu/linker/); the
# plain image's g_config, which it receives, is in RAM, and the check tells them apart.
foreach(pair "kCalibratedConfig;${mcu_calibrated_image_m4f};lt" "g_config;${mcu_image_m4f};ge")
  list(GET pair 0 symbol)
  list(GET pair 1 image)
  list(GET pair 2 op)
  add_test(NAME mcu_${symbol}_address_${op}_ram
           COMMAND bash -c "a=$(arm-none-eabi-nm -C \"$1\" | grep -E \" [A-Za-z] ([a-z:(). ]*::)?$2$\" | cut -d' ' -f1) && echo \"$2 at 0x$a\" && [ $((16#$a)) -$3 $((0x20000000)) ]"
                   bash ${image} ${symbol} ${op})
endforeach()
add_test(NAME mcu_calibrated_image_refuses_other_config
         COMMAND bash ${run_qemu} ${mcu_board_m4f} ${mcu_calibrated_image_m4f} ${work}/ch4-short.tgin
                 ${work}/calibrated-refused.tgout)
set_tests_properties(mcu_calibrated_image_refuses_other_config PROPERTIES FIXTURES_REQUIRED mcu_ch4_short
                     PASS_REGULAR_EXPRESSION "the recording's configuration is not the one in flash")

# The stages image (the model binding timed, toolchain/replay/timed_model.hpp) computes the
# same outputs.
add_test(NAME mcu_bitexact_ch4_lwr_short_all_families_stages_m4f
         COMMAND bash ${replay_compare} $<TARGET_FILE:tauguard-mcu-compare> ${mcu_board_m4f} ${mcu_stages_image_m4f}
                 ${work}/ch4-short.tgin ${work}/ch4-short.expected.tgout ${work}/ch4-short.stages-m4f.tgout)
set_tests_properties(mcu_bitexact_ch4_lwr_short_all_families_stages_m4f PROPERTIES FIXTURES_REQUIRED mcu_ch4_short)

# The compare can fail and names what differs: one bit of r[2] (field element 28) flipped
# in cycle 1234 of the host's own outputs.
add_test(NAME mcu_compare_names_first_difference
         COMMAND sh -c "\"$1\" \"$3\" \"$4\" 1234 28 && \"$2\" \"$3\" \"$4\"; test $? -eq 1" sh
                 $<TARGET_FILE:tauguard-mcu-corrupt> $<TARGET_FILE:tauguard-mcu-compare>
                 ${work}/ch4-short.expected.tgout ${work}/ch4-short.corrupt.tgout)
set_tests_properties(mcu_compare_names_first_difference PROPERTIES FIXTURES_REQUIRED mcu_ch4_short
                     PASS_REGULAR_EXPRESSION "first difference at cycle 1234 \\(input sequence 1235\\), field r\\[2\\]")
# The image refuses a file that is not a replay input of its build (exit 4), here an output file.
add_test(NAME mcu_image_rejects_foreign_input
         COMMAND bash ${run_qemu} ${mcu_board_m3} ${mcu_image_m3} ${work}/ch4-short.expected.tgout ${work}/foreign.tgout)
set_tests_properties(mcu_image_rejects_foreign_input PROPERTIES FIXTURES_REQUIRED mcu_ch4_short
                     PASS_REGULAR_EXPRESSION "not a replay input of this build")
