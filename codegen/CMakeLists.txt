# The offline toolchain: robot descriptions, symbolic derivation, base parameters, emission.
add_library(tauguard_codegen STATIC
  expr/graph.cpp expr/evaluate.cpp expr/calculus.cpp
  dynamics/identified_model.cpp
  dynamics/vec3.cpp dynamics/symbolic_model.cpp dynamics/base_parameters.cpp
  dynamics/closed_form.cpp dynamics/regressor_pieces.cpp dynamics/derived_model.cpp
  dynamics/model_band.cpp
  emit/cpp_function.cpp emit/model_files.cpp emit/summary.cpp
  emit/fixed_function.cpp emit/fixed_model_files.cpp emit/detector_header.cpp
  fixed/range_analysis.cpp fixed/fixed_plan.cpp fixed/fixed_eval.cpp)
# The robot descriptions come from formats/robot/; the plan interpreter runs the firmware's
# own fixed-point operations (tauguard_fixed).
target_link_libraries(tauguard_codegen PUBLIC tauguard_include_root tauguard_robot_urdf tauguard_detector_file tauguard_filters tauguard_fixed Eigen3::Eigen
                      PkgConfig::GINAC yaml-cpp)

# The robots' generated models are made by the build (toolchain/cmake/TauguardRobots.cmake,
# robots/CMakeLists.txt); what is still checked in (the filter designs, the shipped
# calibrations) is rewritten by the regenerate target.
add_custom_target(regenerate)

# The detector's low-pass filters (codegen/filters, docs/filters.md): no CAS, so the tool
# and its tests do not pull in GiNaC.
add_library(tauguard_filters STATIC filters/butterworth.cpp)
target_link_libraries(tauguard_filters PUBLIC tauguard_include_root tauguard_fixed)

# Every shipped filter design, "name order cutoff_hz rate_hz", written to
# firmware/generated/filters/<name>.hpp. 20 Hz is our choice for the thesis's Chapter 3
# 5th-order Butterworth (the thesis gives no cutoff); 333.3333333333333 Hz is its Chapter 5
# 3 ms cycle.
set(TAUGUARD_FILTERS
  "butterworth5_20hz_1khz 5 20 1000"
  "butterworth5_20hz_333hz 5 20 333.3333333333333"
  CACHE INTERNAL "filter designs with checked-in generated constants")
# tauguard_filter_arguments(spec name_var args_var): the name of a TAUGUARD_FILTERS entry and
# the tauguard-filter arguments that write it (the regenerate target and the drift tests in
# tests/CMakeLists.txt use the same).
function(tauguard_filter_arguments spec name_var args_var)
  separate_arguments(f UNIX_COMMAND "${spec}")
  list(GET f 0 name)
  list(GET f 1 order)
  list(GET f 2 cutoff)
  list(GET f 3 rate)
  set(${name_var} ${name} PARENT_SCOPE)
  set(${args_var} --quiet --order ${order} --cutoff-hz ${cutoff} --rate-hz ${rate} --name ${name}
      --out firmware/generated/filters --source-root . PARENT_SCOPE)
endfunction()
set(filter_regen_commands)
foreach(spec IN LISTS TAUGUARD_FILTERS)
  tauguard_filter_arguments("${spec}" name args)
  list(APPEND filter_regen_commands COMMAND $<TARGET_FILE:tauguard-filter> ${args})
endforeach()
add_custom_target(regenerate_filters ${filter_regen_commands}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Regenerating firmware/generated/filters"
  VERBATIM)
add_dependencies(regenerate regenerate_filters)
