# Robots as data (docs/detector-file.md, "Adding a robot"): a robot is its description
# (robots/<name>.yaml or a URDF with overrides) and a detector file (<name>_detector.yaml);
# the build runs tauguard-gen on them and makes everything else, in the build tree:
#
#   <build>/generated/robots/<name>/<name>_model{,_fx,_fx_aux}.cpp, their headers, the
#       fixed-point report and bounds (the generated model, double and fixed point), and
#       <name>_detector.hpp (the detector's binding to that model and its constexpr
#       defaults, tauguard::detector::robots::<name>::kDefaults / kFixedConfig);
#   <build>/generated/robots/tauguard_robots.hpp: TAUGUARD_ROBOTS(X), the one registry of
#       every robot with a detector file, which the host programs (host_sim's scenes, the
#       calibration replay, identification, the FRI shim) read.
#
# tauguard_add_robot(DETECTOR <file> [NAME <name>])
#     A robot with its detector: in every host program of this build. NAME defaults to the
#     file's top-level 'robot:' field, which tauguard-gen checks again.
# tauguard_add_robot(NAME <name> DESCRIPTION <file> [MODEL_BAND <file>])
#     A generated model only (no detector, not in the registry): for tests.
#
# In this repository the models' sources go into tauguard_models_double and
# tauguard_models_fixed (firmware/), which every user of a generated header links;
# tauguard_generated_robots builds them all. From the installed package (find_package(tauguard),
# docs/package.md; its config sets TAUGUARD_PACKAGE) each robot is its own libraries:
#   tauguard_robot_<name>         the integer-only model functions the detector calls and the
#                                 generated headers, linking tauguard::detector (an image's)
#   tauguard_robot_<name>_aux     the other fixed-point functions (regressors and the like)
#   tauguard_robot_<name>_double  the double-precision model
include_guard(GLOBAL)

set(TAUGUARD_GENERATED_ROBOTS_DIR ${CMAKE_BINARY_DIR}/generated/robots
    CACHE INTERNAL "where the build writes the generated robots")
file(MAKE_DIRECTORY ${TAUGUARD_GENERATED_ROBOTS_DIR})
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL tauguard_write_robot_registry)

function(_tauguard_robot_name_from_file file out_var)
  file(STRINGS ${file} lines REGEX "^robot:[ \t]*[A-Za-z_][A-Za-z0-9_]*")
  list(LENGTH lines n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "tauguard_add_robot: ${file}: no single top-level 'robot: <name>' line (name: letters, digits, _); give NAME")
  endif()
  string(REGEX REPLACE "^robot:[ \t]*([A-Za-z_][A-Za-z0-9_]*).*" "\\1" name "${lines}")
  set(${out_var} ${name} PARENT_SCOPE)
endfunction()

function(tauguard_add_robot)
  cmake_parse_arguments(R "" "NAME;DETECTOR;DESCRIPTION;MODEL_BAND" "" ${ARGN})
  if(R_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "tauguard_add_robot: unknown arguments: ${R_UNPARSED_ARGUMENTS}")
  endif()
  if(R_DETECTOR AND R_DESCRIPTION)
    message(FATAL_ERROR "tauguard_add_robot: give DETECTOR (which names its description) or DESCRIPTION, not both")
  endif()
  if(NOT R_DETECTOR AND NOT R_DESCRIPTION)
    message(FATAL_ERROR "tauguard_add_robot: give DETECTOR <file> (or NAME and DESCRIPTION for a model only)")
  endif()
  set(input ${R_DETECTOR}${R_DESCRIPTION})
  get_filename_component(input ${input} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT EXISTS ${input})
    message(FATAL_ERROR "tauguard_add_robot: ${input}: no such file")
  endif()
  set(name ${R_NAME})
  if(NOT name)
    if(R_DESCRIPTION)
      message(FATAL_ERROR "tauguard_add_robot: DESCRIPTION needs NAME")
    endif()
    _tauguard_robot_name_from_file(${input} name)
  endif()
  if(NOT name MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    message(FATAL_ERROR "tauguard_add_robot: NAME '${name}': letters, digits and _ only (it names a C++ namespace)")
  endif()
  get_property(known GLOBAL PROPERTY TAUGUARD_ALL_ROBOTS)
  if(name IN_LIST known)
    get_property(first GLOBAL PROPERTY TAUGUARD_ROBOT_${name}_INPUT)
    message(FATAL_ERROR "tauguard_add_robot: robot '${name}' of ${input} clashes with the robot of ${first}")
  endif()
  set_property(GLOBAL APPEND PROPERTY TAUGUARD_ALL_ROBOTS ${name})
  set_property(GLOBAL PROPERTY TAUGUARD_ROBOT_${name}_INPUT ${input})

  set(out ${TAUGUARD_GENERATED_ROBOTS_DIR})
  set(dir ${out}/${name})
  set(outputs ${dir}/${name}_model.hpp ${dir}/${name}_model.cpp ${dir}/${name}_model_fx.hpp
      ${dir}/${name}_model_fx.cpp ${dir}/${name}_model_fx_aux.cpp ${dir}/${name}_model_fx_bounds.hpp
      ${dir}/${name}_model_fx_report.json)
  # The banner records the inputs relative to the project that names the robot.
  set(band_dependency)
  if(R_DETECTOR)
    list(APPEND outputs ${dir}/${name}_detector.hpp)
    set(args --detector ${input} --depfile ${dir}/${name}.d)
    set(depfile DEPFILE ${dir}/${name}.d)
    set_property(GLOBAL APPEND PROPERTY TAUGUARD_REGISTERED_ROBOTS ${name})
  else()
    set(args --robot ${input} --name ${name})
    if(R_MODEL_BAND)
      get_filename_component(band ${R_MODEL_BAND} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
      list(APPEND args --model-band ${band})
      set(band_dependency ${band})
    else()
      list(APPEND args --no-model-band)
    endif()
    set(depfile)
  endif()
  # The generator: this build's, or the installed package's imported executable.
  if(TAUGUARD_PACKAGE)
    set(generator tauguard::tauguard-gen)
    set(generator_dependency $<TARGET_FILE:tauguard::tauguard-gen>)
  else()
    set(generator tauguard-gen)
    set(generator_dependency tauguard-gen)  # the target: built before it runs
  endif()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out}
    COMMAND $<TARGET_FILE:${generator}> --quiet ${args} --out ${out} --source-root ${CMAKE_SOURCE_DIR}
    DEPENDS ${generator_dependency} ${input} ${band_dependency}
    ${depfile}
    COMMENT "tauguard-gen: robot ${name} from ${input}"
    VERBATIM)
  add_custom_target(tauguard_robot_${name}_files DEPENDS ${outputs})
  if(NOT TAUGUARD_PACKAGE)
    add_dependencies(tauguard_generated_robots tauguard_robot_${name}_files)
    target_sources(tauguard_models_double PRIVATE ${dir}/${name}_model.cpp)
    target_sources(tauguard_models_fixed PRIVATE ${dir}/${name}_model_fx.cpp ${dir}/${name}_model_fx_aux.cpp)
    return()
  endif()
  add_library(tauguard_robot_${name} STATIC ${dir}/${name}_model_fx.cpp)
  add_dependencies(tauguard_robot_${name} tauguard_robot_${name}_files)
  target_include_directories(tauguard_robot_${name} PUBLIC ${out})
  target_link_libraries(tauguard_robot_${name} PUBLIC tauguard::detector)
  # Built when something links them (an image links only the first).
  add_library(tauguard_robot_${name}_aux STATIC EXCLUDE_FROM_ALL ${dir}/${name}_model_fx_aux.cpp)
  target_link_libraries(tauguard_robot_${name}_aux PUBLIC tauguard_robot_${name})
  add_library(tauguard_robot_${name}_double STATIC EXCLUDE_FROM_ALL ${dir}/${name}_model.cpp)
  target_link_libraries(tauguard_robot_${name}_double PUBLIC tauguard_robot_${name})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # Integer only: any floating point in the fixed-point functions fails their build; -g0:
    # debug information over these long straight-line functions multiplies the compile time.
    target_compile_options(tauguard_robot_${name} PRIVATE -mgeneral-regs-only -g0)
    target_compile_options(tauguard_robot_${name}_aux PRIVATE -mgeneral-regs-only -g0)
  endif()
endfunction()

# Writes the registry once every directory has added its robots (called deferred, at the end
# of the top-level directory); rewritten only when its text changes, so that a reconfigure
# recompiles nothing.
function(tauguard_write_robot_registry)
  get_property(robots GLOBAL PROPERTY TAUGUARD_REGISTERED_ROBOTS)
  set(includes)
  set(entries)
  set(names)
  foreach(name IN LISTS robots)
    string(APPEND includes "#include \"${name}/${name}_detector.hpp\"\n")
    string(APPEND entries " \\\n  X(${name})")
    list(APPEND names ${name})
  endforeach()
  list(JOIN names ", " joined)
  set(text "// GENERATED FILE - DO NOT EDIT.
// Generator: tauguard_write_robot_registry (toolchain/cmake/TauguardRobots.cmake)
//
// Every robot of this build with a detector file (tauguard_add_robot(DETECTOR ...)): the one
// list the host programs read. X(name) names tauguard::detector::robots::<name> (kDefaults,
// kFixedConfig, kDof) and its model binding tauguard::detector::models::<name>::Model<Arith>.
#pragma once

${includes}
#define TAUGUARD_ROBOTS(X)${entries}

namespace tauguard::detector {
// The names, comma separated, for messages.
inline constexpr const char* kRobotNames = \"${joined}\";
}  // namespace tauguard::detector
")
  set(file ${TAUGUARD_GENERATED_ROBOTS_DIR}/tauguard_robots.hpp)
  set(old)
  if(EXISTS ${file})
    file(READ ${file} old)
  endif()
  if(NOT old STREQUAL text)
    file(WRITE ${file} "${text}")
  endif()
endfunction()
