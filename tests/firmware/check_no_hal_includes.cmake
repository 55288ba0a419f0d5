# The firmware never includes the HAL (after ArduPilot's AP_HAL: the application talks to
# interfaces and never includes a backend; here the detector does not even need the
# interfaces, it takes an Input and returns an Output). Fails, naming file and line, if any
# source under DIR includes a header of hal/.
# Run as: cmake -DDIR=<dir> -DHAL=<hal dir> -P check_no_hal_includes.cmake
file(GLOB hal_rooms RELATIVE ${HAL} ${HAL}/*)
set(rooms "")
foreach(room IN LISTS hal_rooms)
  if(IS_DIRECTORY ${HAL}/${room})
    list(APPEND rooms ${room})
  endif()
endforeach()
list(JOIN rooms "|" alternatives)
file(GLOB_RECURSE sources ${DIR}/*.hpp ${DIR}/*.cpp ${DIR}/*.h)
set(found 0)
foreach(src IN LISTS sources)
  file(STRINGS ${src} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<](tauguard/)?(hal/)?(${alternatives})/")
  foreach(line IN LISTS lines)
    message(SEND_ERROR "${src}: includes the HAL: ${line}")
    set(found 1)
  endforeach()
endforeach()
list(LENGTH sources n)
if(found)
  message(FATAL_ERROR "firmware must not include hal/ (rooms: ${alternatives})")
endif()
message(STATUS "no hal/ include in ${n} files under ${DIR} (rooms: ${alternatives})")
