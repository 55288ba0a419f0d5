# Fails when an object file refers to the heap, exceptions, RTTI or stdio: the firmware's
# safety subset. Run as: cmake -DNM=<nm> -DOBJECT=<file.o> -P check_firmware_symbols.cmake
# The undefined symbols are what the object needs from outside: any of these means the
# code allocates, throws, uses typeid/dynamic_cast or prints.
execute_process(COMMAND ${NM} -C -u ${OBJECT} OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${OBJECT}")
endif()
set(forbidden "operator new" "operator delete" "malloc" "calloc" "realloc" "free"
              "__cxa_allocate_exception" "__cxa_throw" "__cxa_begin_catch" "__gxx_personality"
              "typeinfo" "__dynamic_cast" "printf" "puts" "fwrite" "std::cout" "fopen")
set(found "")
foreach(sym IN LISTS forbidden)
  string(FIND "${undefined}" "${sym}" at)
  if(NOT at EQUAL -1)
    list(APPEND found "${sym}")
  endif()
endforeach()
if(found)
  message(FATAL_ERROR "${OBJECT} uses forbidden symbols: ${found}")
endif()
message(STATUS "${OBJECT}: no heap, exception, RTTI or stdio symbols")
