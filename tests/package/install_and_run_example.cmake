# cmake -DBUILD=<tauguard build> -DEXAMPLE=<examples/cortex-m4-detector> -DWORK=<dir> -DQEMU=<qemu-system-arm>
#       -P install_and_run_example.cmake
# Installs the build into WORK/prefix, builds the example against it from scratch in
# WORK/example and runs its image on mps2-an386; fails on any step's error or a non-zero exit.
foreach(v BUILD EXAMPLE WORK QEMU)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "install_and_run_example.cmake: -D${v}=... missing")
  endif()
endforeach()
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
run("configuring the example" ${CMAKE_COMMAND} -S ${EXAMPLE} -B ${WORK}/example -G Ninja -DCMAKE_PREFIX_PATH=${prefix}
    --toolchain ${prefix}/share/tauguard/toolchain/cortex-m4f.cmake)
run("building the example" ${CMAKE_COMMAND} --build ${WORK}/example)
message("${last_output}")
run("running the image" timeout 120 ${QEMU} -M mps2-an386 -nographic -monitor none
    -semihosting-config enable=on,target=native -kernel ${WORK}/example/arm3-detector.elf)
message("${last_output}")
