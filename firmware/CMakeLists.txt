# The detector firmware.

# The fixed-point runtime (header-only, integer-only): fixed/.
add_library(tauguard_fixed INTERFACE)
target_include_directories(tauguard_fixed INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tauguard_fixed INTERFACE tauguard_include_root)

# For now: the generated double-precision model functions of every
# shipped robot (firmware/generated/<robot>/), checked in so that MCU builds need no CAS.
set(model_sources)
foreach(robot IN LISTS TAUGUARD_ROBOTS)
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/generated/${robot}/${robot}_model.cpp)
  if(NOT EXISTS ${src} OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/generated/${robot}/${robot}_model_fx_aux.cpp)
    # Only while bootstrapping a new robot: the generator must be built before its output.
    message(WARNING "tauguard: ${src} is missing; build the 'regenerate' target, then reconfigure")
    return()
  endif()
  list(APPEND model_sources ${src})
  # _fx.cpp: the functions the detector calls (what a firmware image compiles); _fx_aux.cpp:
  # the others, for tests and host tools.
  list(APPEND model_fx_sources ${CMAKE_CURRENT_SOURCE_DIR}/generated/${robot}/${robot}_model_fx.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/generated/${robot}/${robot}_model_fx_aux.cpp)
endforeach()
add_library(tauguard_models_double STATIC ${model_sources})
target_include_directories(tauguard_models_double PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/generated)

# The integer-only twins (generated/<robot>/<robot>_model_fx.*). Built with
# -mgeneral-regs-only on x86-64, so any floating point in them fails the build.
add_library(tauguard_models_fixed STATIC ${model_fx_sources})
target_include_directories(tauguard_models_fixed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/generated)
target_link_libraries(tauguard_models_fixed PUBLIC tauguard_fixed)
# -O2: at -O3 GCC spends twice the time on these long straight-line functions for no gain.
target_compile_options(tauguard_models_fixed PRIVATE -O2)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(tauguard_models_fixed PRIVATE -mgeneral-regs-only)
endif()

if(TAUGUARD_SANITIZE)
  # Generated straight-line code does no pointer arithmetic of its own (fixed-size array
  # references only), and instrumenting its thousands of operations costs minutes of build
  # time. The fixed-point arithmetic it calls stays covered: the runtime's tests and the
  # plan interpreter (codegen/fixed/fixed_eval, which runs the same fx:: operations) are
  # instrumented.
  target_compile_options(tauguard_models_double PRIVATE -fno-sanitize=all)
  target_compile_options(tauguard_models_fixed PRIVATE -fno-sanitize=all)
endif()

# The detector (firmware/detector/): header-only, a template over the arithmetic (fixed or
# double twin) and the robot's model binding (detector/models/<robot>.hpp).
add_library(tauguard_detector INTERFACE)
target_include_directories(tauguard_detector INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tauguard_detector INTERFACE tauguard_fixed tauguard_models_double tauguard_models_fixed)
