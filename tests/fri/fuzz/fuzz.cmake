# The libFuzzer target of the FRI datagram codec, built with Debian's clang 14 (the project's
# compiler is GCC, which has no libFuzzer). An add_custom_command that calls clang++ on the
# fuzz target and the codec's four OS-free sources is all it takes: the codec depends on
# nothing but headers (no project library is linked; the LWR's generated headers come
# first), so an ExternalProject (a second CMake
# project with its own configure step, as toolchain/mcu needs for a cross toolchain) would
# add machinery for nothing. The depfile gives Ninja the header dependencies.
#
#   ctest -R fuzz_fri                      20000 runs, a few seconds (CI)
#   bash toolchain/fuzz-fri.sh [BUILD_DIR]  >= 10^7 executions, prints executions and coverage
find_program(TAUGUARD_CLANGXX NAMES clang++-14 clang++)
file(GLOB tauguard_libfuzzer_runtime /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a)
if(NOT TAUGUARD_CLANGXX OR NOT tauguard_libfuzzer_runtime)
  message(STATUS "tauguard: no clang++ with libFuzzer (Debian packages clang-14, libclang-rt-14-dev): FRI fuzzer not built")
  return()
endif()

set(fri_fuzz_sources
    ${CMAKE_CURRENT_LIST_DIR}/fuzz_fri_parser.cpp
    ${PROJECT_SOURCE_DIR}/hal/fri/measurement_codec.cpp
    ${PROJECT_SOURCE_DIR}/hal/fri/command_codec.cpp
    ${PROJECT_SOURCE_DIR}/hal/fri/rejection.cpp
    ${PROJECT_SOURCE_DIR}/hal/fri/plausibility.cpp)
set(fri_fuzzer ${CMAKE_CURRENT_BINARY_DIR}/fuzz/fuzz_fri_parser)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
add_custom_command(
  OUTPUT ${fri_fuzzer}
  COMMAND ${TAUGUARD_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
          -I${TAUGUARD_INCLUDE_ROOT} -I${PROJECT_SOURCE_DIR}/firmware -I${PROJECT_SOURCE_DIR}/firmware/generated
          -I${TAUGUARD_GENERATED_ROBOTS_DIR}
          -MD -MF ${fri_fuzzer}.d ${fri_fuzz_sources} -o ${fri_fuzzer}
  DEPENDS ${fri_fuzz_sources} tauguard_robot_lwr4_files
  DEPFILE ${fri_fuzzer}.d
  COMMENT "clang++ -fsanitize=fuzzer,address,undefined: fuzz_fri_parser"
  VERBATIM)
add_custom_target(fuzz_fri_parser ALL DEPENDS ${fri_fuzzer})

# The seed corpus (a plausible measurement and its reply), written by a small GCC program.
add_executable(fuzz_fri_make_seeds ${CMAKE_CURRENT_LIST_DIR}/make_seeds.cpp)
target_link_libraries(fuzz_fri_make_seeds PRIVATE tauguard_fri)
set(fri_seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz_fri_seeds)
set(fri_work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_fri_work)
add_test(NAME fuzz_fri_seeds
         COMMAND sh -c "rm -rf '${fri_work}' && mkdir -p '${fri_work}' '${fri_seeds}' && '$<TARGET_FILE:fuzz_fri_make_seeds>' '${fri_seeds}'")
set_tests_properties(fuzz_fri_seeds PROPERTIES FIXTURES_SETUP fri_seeds)
# A short run from the seeds; what it finds goes to the (fresh) work directory, never to
# the seeds. Fixed seed, so a failure reproduces.
add_test(NAME fuzz_fri_parser_short
         COMMAND ${fri_fuzzer} -runs=20000 -seed=1 -max_len=1024 ${fri_work} ${fri_seeds})
set_tests_properties(fuzz_fri_parser_short PROPERTIES FIXTURES_REQUIRED fri_seeds)
