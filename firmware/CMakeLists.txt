# The detector firmware.

# The fixed-point runtime (header-only, integer-only): fixed/.
add_library(tauguard_fixed INTERFACE)
target_include_directories(tauguard_fixed INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# For now: the generated double-precision model functions of every
# shipped robot (firmware/generated/<robot>/), checked in so that MCU builds need no CAS.
set(model_sources)
foreach(robot IN LISTS TAUGUARD_ROBOTS)
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/generated/${robot}/${robot}_model.cpp)
  if(NOT EXISTS ${src})
    # Only while bootstrapping a new robot: the generator must be built before its output.
    message(WARNING "tauguard: ${src} is missing; build the 'regenerate' target, then reconfigure")
    return()
  endif()
  list(APPEND model_sources ${src})
endforeach()
add_library(tauguard_models_double STATIC ${model_sources})
target_include_directories(tauguard_models_double PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/generated)
