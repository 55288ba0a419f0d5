# The libFuzzer target of the CAN receiving path (hal/can/: classify, CRC, decoders, the
# cycle receiver), built with Debian's clang 14 like the FRI parser's (tests/fri/fuzz/
# fuzz.cmake says why a custom command is enough). Only in the plain build: the target is
# instrumented with ASan and UBSan by clang itself, whatever the host build's flags.
#
#   ctest -R fuzz_can                      20000 runs from a seed, a few seconds (CI)
#   bash toolchain/fuzz.sh can [BUILD_DIR] >= 10^7 executions, prints executions and coverage
if(TAUGUARD_SANITIZE)
  return()
endif()
find_program(TAUGUARD_CLANGXX NAMES clang++-14 clang++)
file(GLOB tauguard_libfuzzer_runtime /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a)
if(NOT TAUGUARD_CLANGXX OR NOT tauguard_libfuzzer_runtime)
  message(STATUS "tauguard: no clang++ with libFuzzer (Debian packages clang-14, libclang-rt-14-dev): CAN fuzzer not built")
  return()
endif()

set(can_fuzz_sources ${CMAKE_CURRENT_LIST_DIR}/fuzz_can_receiver.cpp ${PROJECT_SOURCE_DIR}/hal/can/protocol.cpp
    ${PROJECT_SOURCE_DIR}/hal/can/cycle_receiver.cpp)
set(can_fuzz_headers ${CMAKE_CURRENT_LIST_DIR}/fuzz_can_script.hpp)
set(can_fuzzer ${CMAKE_CURRENT_BINARY_DIR}/fuzz/fuzz_can_receiver)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
add_custom_command(
  OUTPUT ${can_fuzzer}
  COMMAND ${TAUGUARD_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
          -I${TAUGUARD_INCLUDE_ROOT} -I${CMAKE_CURRENT_LIST_DIR} -MD -MF ${can_fuzzer}.d ${can_fuzz_sources} -o ${can_fuzzer}
  DEPENDS ${can_fuzz_sources} ${can_fuzz_headers}
  DEPFILE ${can_fuzzer}.d
  COMMENT "clang++ -fsanitize=fuzzer,address,undefined: fuzz_can_receiver"
  VERBATIM)
add_custom_target(fuzz_can_receiver ALL DEPENDS ${can_fuzzer})

# The seed: one clean cycle of the fuzz script (make_can_seed.cpp). Without it the short
# run would rarely reach a clean cycle, where the payload check is.
add_executable(fuzz_can_make_seed ${CMAKE_CURRENT_LIST_DIR}/make_can_seed.cpp)
target_include_directories(fuzz_can_make_seed PRIVATE ${CMAKE_CURRENT_LIST_DIR})
set(can_seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz_can_seeds)
set(can_work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_can_work)
add_test(NAME fuzz_can_seeds
         COMMAND sh -c "rm -rf '${can_work}' && mkdir -p '${can_work}' '${can_seeds}' && '$<TARGET_FILE:fuzz_can_make_seed>' '${can_seeds}/clean_cycle'")
set_tests_properties(fuzz_can_seeds PROPERTIES FIXTURES_SETUP can_seeds)
add_test(NAME fuzz_can_receiver_short
         COMMAND ${can_fuzzer} -runs=20000 -seed=1 -max_len=512 ${can_work} ${can_seeds})
set_tests_properties(fuzz_can_receiver_short PROPERTIES FIXTURES_REQUIRED can_seeds)
# The seed really is a clean cycle, so the short run starts at the payload check.
add_test(NAME fuzz_can_seed_is_a_clean_cycle COMMAND ${can_fuzzer} ${can_seeds}/clean_cycle)
set_tests_properties(fuzz_can_seed_is_a_clean_cycle PROPERTIES FIXTURES_REQUIRED can_seeds
                     ENVIRONMENT TAUGUARD_FUZZ_TRACE=1 PASS_REGULAR_EXPRESSION "clean cycles: 1\n")
