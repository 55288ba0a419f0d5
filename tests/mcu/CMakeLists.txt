# Issue 8: the Cortex-M images under QEMU, bit-exact with the host build (docs/mcu.md).
#
# The images are a separate CMake project (toolchain/mcu/, cross-compiled with the toolchain
# files of toolchain/cmake/), built here as one ExternalProject per core so that a host build
# has them and ctest runs them; the host halves (recorder, compare, instruction counts) are
# ordinary host programs. Only in the plain build: the sanitizer build would build the same
# images a second time and its instrumentation says nothing about them.
if(TAUGUARD_SANITIZE)
  return()
endif()

find_program(TAUGUARD_ARM_GXX arm-none-eabi-g++)
find_program(TAUGUARD_QEMU_ARM qemu-system-arm)
if(NOT TAUGUARD_ARM_GXX OR NOT TAUGUARD_QEMU_ARM OR NOT EXISTS "${TAUGUARD_ARM_GXX}" OR NOT EXISTS "${TAUGUARD_QEMU_ARM}"
   OR NOT TARGET tauguard_sim_scene OR NOT TARGET tauguard_cal_log)
  # A clear skip instead of a silent absence (install-deps installs both, so CI runs them).
  add_test(NAME mcu_toolchain_present
           COMMAND ${CMAKE_COMMAND} -E echo
                   "SKIPPED: arm-none-eabi-g++ (${TAUGUARD_ARM_GXX}) or qemu-system-arm (${TAUGUARD_QEMU_ARM}) or host_sim's scene/log libraries missing; bash toolchain/install-deps.sh installs the Debian packages gcc-arm-none-eabi, libnewlib-arm-none-eabi, libstdc++-arm-none-eabi-newlib and qemu-system-arm")
  set_tests_properties(mcu_toolchain_present PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
  return()
endif()

# ---- the host programs (toolchain/replay/) ----------------------------------------------
set(replay_dir ${PROJECT_SOURCE_DIR}/toolchain/replay)
add_library(tauguard_replay_file STATIC ${replay_dir}/replay_file.cpp ${replay_dir}/output_fields.cpp)
target_include_directories(tauguard_replay_file PUBLIC ${PROJECT_SOURCE_DIR}/toolchain)
target_link_libraries(tauguard_replay_file PUBLIC tauguard_detector)

add_executable(tauguard-mcu-record ${replay_dir}/record_scene.cpp ${replay_dir}/scene_parameters.cpp)
target_link_libraries(tauguard-mcu-record PRIVATE tauguard_replay_file tauguard_sim_scene tauguard_cal_log)
foreach(tool compare:compare_outputs corrupt:corrupt_output icount:icount_stats)
  string(REPLACE ":" ";" parts ${tool})
  list(GET parts 0 name)
  list(GET parts 1 source)
  add_executable(tauguard-mcu-${name} ${replay_dir}/${source}.cpp)
  target_link_libraries(tauguard-mcu-${name} PRIVATE tauguard_replay_file)
endforeach()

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
               -DCMAKE_BUILD_TYPE=Release
    BUILD_COMMAND ${CMAKE_COMMAND} --build ${dir} -- -j1
    BUILD_ALWAYS TRUE
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${dir}/tauguard-replay.elf ${dir}/tauguard-replay-stages.elf)
  set(mcu_image_${core} ${dir}/tauguard-replay.elf)
  set(mcu_stages_image_${core} ${dir}/tauguard-replay-stages.elf)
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

# Bit-exact: ch5-lwr whole on the M4F; the short all-family ch4-lwr on every core.
add_test(NAME mcu_bitexact_ch5_lwr_m4f
         COMMAND bash ${replay_compare} $<TARGET_FILE:tauguard-mcu-compare> ${mcu_board_m4f} ${mcu_image_m4f}
                 ${work}/ch5-lwr.tgin ${work}/ch5-lwr.expected.tgout ${work}/ch5-lwr.m4f.tgout)
set_tests_properties(mcu_bitexact_ch5_lwr_m4f PROPERTIES FIXTURES_REQUIRED mcu_ch5 PASS_REGULAR_EXPRESSION "bit-exact: 53[0-9]+ cycles")
foreach(core IN LISTS mcu_cores)
  add_test(NAME mcu_bitexact_ch4_lwr_short_all_families_${core}
           COMMAND bash ${replay_compare} $<TARGET_FILE:tauguard-mcu-compare> ${mcu_board_${core}} ${mcu_image_${core}}
                   ${work}/ch4-short.tgin ${work}/ch4-short.expected.tgout ${work}/ch4-short.${core}.tgout)
  set_tests_properties(mcu_bitexact_ch4_lwr_short_all_families_${core} PROPERTIES FIXTURES_REQUIRED mcu_ch4_short)
endforeach()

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
