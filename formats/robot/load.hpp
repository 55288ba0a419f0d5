// Reading robot descriptions: the tauguard YAML format (modified or standard DH) and URDF
// serial chains of revolute joints. Both validate before returning (see validate()).
#pragma once

#include <string>

#include "tauguard/formats/robot/description.hpp"

namespace tauguard::robot {

RobotDescription load_yaml(const std::string& path);
RobotDescription load_yaml_string(const std::string& text, const std::string& name_for_errors);

// URDF: the chain from the root link to its single leaf; fixed joints are merged into the
// moving link before them, rotations within 1e-12 of axis-aligned are snapped to exact
// values. URDF has no acceleration limits and no asymmetric Coulomb friction, so
// `overrides_yaml_path` names a tauguard-urdf-overrides-1 file that gives them per joint
// name (docs/robot-description.md); every joint needs an acceleration limit.
RobotDescription load_urdf(const std::string& path, const std::string& overrides_yaml_path = "");
RobotDescription load_urdf_string(const std::string& xml, const std::string& name_for_errors,
                                  const std::string& overrides_yaml_path = "");

// By file extension: .urdf -> load_urdf, otherwise load_yaml. load_urdf and load are in the
// tauguard_robot_urdf library (urdfdom), load_yaml in tauguard_robot.
RobotDescription load(const std::string& path);

}  // namespace tauguard::robot
