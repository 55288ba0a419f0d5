# Fails when a linked Cortex-M image contains what the firmware must not: the heap,
# exception handling or unwinding, RTTI, stdio, a floating-point helper routine of libgcc
# (__aeabi_f*/__aeabi_d*, the soft-float conversions and comparisons, __addsf3 and kin), or
# (on the cores with an FPU) a floating-point instruction. Every symbol of the image is
# listed (nm: defined and undefined), so a helper pulled in by any object or library is
# found; the whole image is disassembled for the instructions.
# Run as: cmake -DNM=<nm> -DOBJDUMP=<objdump> -DIMAGE=<file.elf> -P check_image.cmake
execute_process(COMMAND ${NM} ${IMAGE} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${IMAGE}")
endif()
# Mangled names: typeinfo is _ZTI/_ZTS, operator new/delete _Zn*/_Zd*.
set(categories heap exceptions rtti stdio float)
set(heap_regex "^(malloc|calloc|realloc|free|_malloc_r|_calloc_r|_realloc_r|_free_r|_sbrk|_sbrk_r|_Zn[wa].*|_Zd[la].*)$")
set(exceptions_regex "^(__cxa_.*|__gxx_personality.*|_Unwind_.*|__gnu_unwind_.*|__aeabi_unwind_cpp_pr[0-9])$")
set(rtti_regex "^(_ZTI.*|_ZTS.*|__dynamic_cast)$")
set(stdio_regex "^(printf|fprintf|sprintf|snprintf|vfprintf|_vfprintf_r|puts|putchar|fputs|fwrite|fopen|fclose|_write|_read)$")
set(float_regex "^(__aeabi_(d[a-z0-9]+|f[a-z0-9]+|c[df][a-z0-9]+|[iu]2[df]|ui2[df]|l2[df]|ul2[df])|__[a-z]+[sd]f[0-9]?)$")
string(REPLACE "\n" ";" lines "${symbols}")
set(failed "")
foreach(line IN LISTS lines)
  # nm prints "[address] TYPE name"; keep the name.
  string(REGEX REPLACE "^[0-9a-fA-F]* *[A-Za-z] +" "" sym "${line}")
  foreach(c IN LISTS categories)
    if(sym MATCHES "${${c}_regex}")
      list(APPEND failed "${c}: ${sym}")
    endif()
  endforeach()
endforeach()
# VFP/FPv4/FPv5 data-processing, conversion, load/store and transfer instructions all have
# a mnemonic starting with 'v' (vadd.f32, vcvt.s32.f64, vldr, vmov, vpush, ...); integer
# Thumb-2 has none.
execute_process(COMMAND ${OBJDUMP} -d --no-show-raw-insn ${IMAGE} OUTPUT_VARIABLE disassembly RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "objdump failed on ${IMAGE}")
endif()
string(REGEX MATCHALL "\n *[0-9a-f]+:\t+v[a-z0-9.]+\t[^\n]*" fpu_lines "${disassembly}")
list(LENGTH fpu_lines fpu_count)
if(fpu_count GREATER 0)
  list(GET fpu_lines 0 first)
  string(STRIP "${first}" first)
  list(APPEND failed "float: ${fpu_count} FPU instructions, the first: ${first}")
endif()
if(failed)
  string(REPLACE ";" "\n  " listing "${failed}")
  message(FATAL_ERROR "${IMAGE} contains forbidden symbols (heap, exceptions, RTTI, stdio or floating-point helper):\n  ${listing}")
endif()
message(STATUS "${IMAGE}: no heap, exception, RTTI, stdio or floating-point helper symbols")
