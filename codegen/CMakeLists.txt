# The offline toolchain: robot descriptions, symbolic derivation, base parameters, emission.
add_library(tauguard_codegen STATIC
  expr/graph.cpp expr/evaluate.cpp expr/calculus.cpp
  robot/description.cpp robot/yaml_fields.cpp robot/load_yaml.cpp robot/load_urdf.cpp
  dynamics/vec3.cpp dynamics/symbolic_model.cpp dynamics/base_parameters.cpp
  dynamics/closed_form.cpp dynamics/regressor_pieces.cpp dynamics/derived_model.cpp
  emit/cpp_function.cpp emit/model_files.cpp emit/summary.cpp
  emit/fixed_function.cpp emit/fixed_model_files.cpp
  fixed/range_analysis.cpp fixed/fixed_plan.cpp fixed/fixed_eval.cpp)
target_include_directories(tauguard_codegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tauguard_codegen PUBLIC Eigen3::Eigen PkgConfig::GINAC yaml-cpp PkgConfig::URDFDOM)
# The plan interpreter runs the firmware's own fixed-point operations.
target_include_directories(tauguard_codegen PUBLIC ${PROJECT_SOURCE_DIR}/firmware)

add_executable(tauguard-gen tools/tauguard_gen.cpp)
target_link_libraries(tauguard-gen PRIVATE tauguard_codegen)

# Every shipped robot and its generated model in firmware/generated/<robot>/.
set(TAUGUARD_ROBOTS lwr4 lwr4_zero_pattern puma560 CACHE INTERNAL "robots with checked-in generated models")
set(regen_commands)
foreach(robot IN LISTS TAUGUARD_ROBOTS)
  list(APPEND regen_commands COMMAND $<TARGET_FILE:tauguard-gen> --quiet --robot robots/${robot}.yaml
       --out firmware/generated --source-root .)
endforeach()
add_custom_target(regenerate ${regen_commands}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Regenerating firmware/generated from robots/*.yaml"
  VERBATIM)
