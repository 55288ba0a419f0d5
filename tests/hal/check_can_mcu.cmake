# Compiles each of SOURCES for the Cortex-M4 with the firmware's flags and checks the
# objects: the firmware symbol check (heap, exceptions, RTTI, stdio), plus no libgcc
# floating-point helper (__aeabi_d*, __aeabi_f*, the soft-float ABI's calls for any double
# or float arithmetic or conversion).
# Run as: cmake -DCXX=<arm g++> -DNM=<arm nm> -DINCLUDE_ROOT=<build>/include (holds the tauguard/ link) -DFIRMWARE=<firmware dir> -DOUT=<dir> -DSOURCES=<a;b>
#               -DSYMBOL_CHECK=<check_firmware_symbols.cmake> -P check_can_mcu.cmake
file(MAKE_DIRECTORY ${OUT})
foreach(src IN LISTS SOURCES)
  get_filename_component(name ${src} NAME_WE)
  set(obj ${OUT}/${name}.o)
  execute_process(COMMAND ${CXX} -std=c++20 -mcpu=cortex-m4 -mthumb -mfloat-abi=soft -O2 -fno-exceptions -fno-rtti
                          -fno-threadsafe-statics -ffunction-sections -fdata-sections -Wall -Wextra -Wpedantic -Werror
                          -I${INCLUDE_ROOT} -I${FIRMWARE} -c ${src} -o ${obj}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${src}: does not build for cortex-m4:\n${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -DNM=${NM} -DOBJECT=${obj} -P ${SYMBOL_CHECK} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${obj}: ${err}")
  endif()
  execute_process(COMMAND ${NM} -u ${obj} OUTPUT_VARIABLE undefined)
  if(undefined MATCHES "__aeabi_[df][a-z0-9]*")
    message(FATAL_ERROR "${obj} uses floating point: ${CMAKE_MATCH_0}")
  endif()
  message(STATUS "${name}: builds for cortex-m4, no heap, exceptions, RTTI, stdio or floating point")
endforeach()
