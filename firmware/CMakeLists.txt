# The detector firmware.

# The fixed-point runtime (header-only, integer-only): fixed/.
add_library(tauguard_fixed INTERFACE)
target_include_directories(tauguard_fixed INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tauguard_fixed INTERFACE tauguard_include_root)

# The generated models of every robot of the build (toolchain/cmake/TauguardRobots.cmake):
# tauguard_add_robot() adds each robot's generated sources to these two libraries and its
# generation to tauguard_generated_robots; their headers are under
# <build>/generated/robots/<robot>/. The double-precision model functions:
add_custom_target(tauguard_generated_robots)
# Their headers alone (constants, limits, the detector defaults), for code that calls no
# model function.
add_library(tauguard_robot_headers INTERFACE)
target_include_directories(tauguard_robot_headers INTERFACE ${TAUGUARD_GENERATED_ROBOTS_DIR} ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/generated)  # generated/: the filter designs and calibrations
add_dependencies(tauguard_robot_headers tauguard_generated_robots)
add_library(tauguard_models_double STATIC)
target_include_directories(tauguard_models_double PUBLIC ${TAUGUARD_GENERATED_ROBOTS_DIR} ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/generated)  # generated/: the filter designs and calibrations
add_dependencies(tauguard_models_double tauguard_generated_robots)

# The integer-only twins (<robot>_model_fx*.cpp). Built with -mgeneral-regs-only on x86-64,
# so any floating point in them fails the build.
add_library(tauguard_models_fixed STATIC)
target_include_directories(tauguard_models_fixed PUBLIC ${TAUGUARD_GENERATED_ROBOTS_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(tauguard_models_fixed tauguard_generated_robots)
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
# double twin) and the robot's model binding (<robot>/<robot>_detector.hpp, generated).
add_library(tauguard_detector INTERFACE)
add_dependencies(tauguard_detector tauguard_generated_robots)
target_include_directories(tauguard_detector INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tauguard_detector INTERFACE tauguard_fixed tauguard_models_double tauguard_models_fixed)
