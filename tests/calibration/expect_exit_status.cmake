# cmake -DSTATUS=N -DTEXT=T "-DCOMMAND=prog|arg|..." -P expect_exit_status.cmake: runs the
# command ('|' separates its arguments, since ';' would be split by add_test) and fails
# unless it exits with status N and its standard error contains T.
string(REPLACE "|" ";" command "${COMMAND}")
execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL STATUS)
  message(FATAL_ERROR "expected exit status ${STATUS}, got ${status}\nstdout: ${out}\nstderr: ${err}")
endif()
string(FIND "${err}" "${TEXT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "'${TEXT}' not in the standard error: ${err}")
endif()
message(STATUS "exit status ${status}, stderr: ${err}")
