# A Cortex-M image for a QEMU mps2 board: one home for what the repository's own images
# (toolchain/mcu/) and a downstream firmware project over the installed package
# (docs/package.md, examples/cortex-m4-detector/) share.
#
# TAUGUARD_MPS2_BOARD_SOURCES: the board's sources (startup code, the mps2 port's UART and
#     timer, semihosting), relative to a root that holds them as the repository does (the
#     repository itself, or the package's share/tauguard/src).
# tauguard_mps2_image_link(<target> LINKER_DIR <dir> CHECK_SCRIPT <file>)
#     Links the executable <target> as an image of the toolchain file's board
#     (TAUGUARD_MCU_BOARD): <dir>/<board>.ld, a map file <target>.map beside it, every heap
#     entry point wrapped to a symbol that exists nowhere (an object that allocates fails the
#     link: "undefined reference to `__wrap_malloc'"), and after the link <file>
#     (check_image.cmake: no heap, exceptions, RTTI, stdio or floating point) and the size.
include_guard(GLOBAL)

set(TAUGUARD_MPS2_BOARD_SOURCES toolchain/mcu/startup/reset.cpp toolchain/mcu/startup/vectors.cpp
    hal/mps2/cmsdk_uart.cpp hal/mps2/cmsdk_timer.cpp hal/semihosting/semihosting.cpp)

# Mangled names: operator new/delete for the 32-bit size_t of AAPCS.
set(_tauguard_heap_symbols malloc calloc realloc free memalign aligned_alloc posix_memalign _malloc_r _calloc_r
    _realloc_r _free_r _sbrk _sbrk_r _Znwj _Znaj _ZnwjRKSt9nothrow_t _ZnajRKSt9nothrow_t _ZnwjSt11align_val_t
    _ZnajSt11align_val_t _ZdlPv _ZdaPv _ZdlPvj _ZdaPvj)

function(tauguard_mps2_image_link target)
  cmake_parse_arguments(I "" "LINKER_DIR;CHECK_SCRIPT" "" ${ARGN})
  if(NOT TAUGUARD_MCU_BOARD)
    message(FATAL_ERROR "tauguard_mps2_image_link(${target}): no TAUGUARD_MCU_BOARD: configure with a toolchain file "
                        "of tauguard (cortex-m3.cmake, cortex-m4f.cmake, cortex-m7.cmake)")
  endif()
  if(NOT EXISTS ${I_LINKER_DIR}/${TAUGUARD_MCU_BOARD}.ld OR NOT EXISTS ${I_CHECK_SCRIPT})
    message(FATAL_ERROR "tauguard_mps2_image_link(${target}): no ${I_LINKER_DIR}/${TAUGUARD_MCU_BOARD}.ld or no ${I_CHECK_SCRIPT}")
  endif()
  set(no_heap)
  foreach(s IN LISTS _tauguard_heap_symbols)
    list(APPEND no_heap "-Wl,--wrap=${s}")
  endforeach()
  set_target_properties(${target} PROPERTIES SUFFIX ".elf")
  target_compile_definitions(${target} PRIVATE TAUGUARD_MCU_BOARD_NAME="${TAUGUARD_MCU_BOARD}"
                                                TAUGUARD_MCU_CORE_NAME="${TAUGUARD_MCU_CORE}")
  target_link_options(${target} PRIVATE -L${I_LINKER_DIR} -T${I_LINKER_DIR}/${TAUGUARD_MCU_BOARD}.ld
                      -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${target}.map -Wl,--cref ${no_heap})
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${I_LINKER_DIR}/${TAUGUARD_MCU_BOARD}.ld
               ${I_LINKER_DIR}/cortex_m_sections.ld)
  add_custom_command(TARGET ${target} POST_BUILD
                     COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP} -DIMAGE=$<TARGET_FILE:${target}>
                             -P ${I_CHECK_SCRIPT}
                     COMMAND ${TAUGUARD_MCU_SIZE} $<TARGET_FILE:${target}>
                     VERBATIM)
endfunction()
