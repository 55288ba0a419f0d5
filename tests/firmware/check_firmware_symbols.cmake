# Fails when an object file refers to the heap, exceptions, RTTI or stdio: the firmware's
# safety subset. Run as: cmake -DNM=<nm> -DOBJECT=<file.o> -P check_firmware_symbols.cmake
# The undefined symbols are what the object needs from outside: any of these means the
# code allocates, throws, uses typeid/dynamic_cast or prints. Whole (demangled) symbol
# names are compared, so that e.g. a sanitizer's __asan_stack_malloc_1 is not taken for
# malloc.
execute_process(COMMAND ${NM} -C -u ${OBJECT} OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${OBJECT}")
endif()
set(forbidden_regex
    "^(malloc|calloc|realloc|free|aligned_alloc|posix_memalign)$"
    "^operator (new|delete)"
    "^__cxa_(allocate_exception|throw|begin_catch|rethrow)$"
    "^__gxx_personality"
    "^typeinfo "
    "^__dynamic_cast$"
    "^(printf|fprintf|sprintf|snprintf|puts|putchar|fputs|fwrite|fopen|fclose)$"
    "^std::(cout|cerr|clog)$")
string(REPLACE "\n" ";" lines "${undefined}")
set(found "")
foreach(line IN LISTS lines)
  # nm -u prints "                 U name"; keep the name.
  string(REGEX REPLACE "^ *U +" "" sym "${line}")
  foreach(re IN LISTS forbidden_regex)
    if(sym MATCHES "${re}")
      list(APPEND found "${sym}")
    endif()
  endforeach()
endforeach()
if(found)
  message(FATAL_ERROR "${OBJECT} uses forbidden symbols: ${found}")
endif()
message(STATUS "${OBJECT}: no heap, exception, RTTI or stdio symbols")
