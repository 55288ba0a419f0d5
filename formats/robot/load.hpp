// Reading robot descriptions: the tauguard YAML format (modified or standard DH) and URDF
// serial chains of revolute joints. Both validate before returning (see validate()).
#pragma once

#include <string>

#include "tauguard/formats/robot/description.hpp"

namespace tauguard::robot {

RobotDescription load_yaml(const std::string& path);
RobotDescription load_yaml_string(const std::string& text, const std::string& name_for_errors);

// Which part of a URDF tree is the robot: the joints from `base_link` down to `tip_link`.
// Empty names take the defaults: the URDF's root link, and the end of the only branch that
// has moving joints (a tree whose moving joints lie on two branches needs a tip_link).
struct UrdfChain {
  std::string base_link;
  std::string tip_link;
};

// URDF: the chain from the base link to the tip link. Fixed joints before the first moving
// joint move the base frame; every body rigidly attached to a moving link (through fixed
// joints, on the chain or off it) is merged into that link; bodies hanging off the base are
// not part of the arm. Rotations within 1e-12 of axis-aligned are snapped to exact values.
// URDF has no acceleration limits and no asymmetric Coulomb friction, so
// `overrides_yaml_path` names a tauguard-urdf-overrides-1 file that gives them per joint
// name, and may name the chain's base_link and tip_link (docs/robot-description.md); every
// joint needs an acceleration limit. `chain` names them from the caller; a name given both
// there and in the overrides file must agree.
RobotDescription load_urdf(const std::string& path, const std::string& overrides_yaml_path = "",
                           const UrdfChain& chain = {});
RobotDescription load_urdf_string(const std::string& xml, const std::string& name_for_errors,
                                  const std::string& overrides_yaml_path = "", const UrdfChain& chain = {});

// "<dir>/<name>_urdf_overrides.yaml" for "<dir>/<name>.urdf", "" for another file.
std::string default_urdf_overrides_path(const std::string& urdf_path);

// By file extension: .urdf -> load_urdf (with the overrides file beside it, when there is
// one: default_urdf_overrides_path), otherwise load_yaml. load_urdf and load are in the
// tauguard_robot_urdf library (urdfdom), load_yaml in tauguard_robot.
RobotDescription load(const std::string& path);

}  // namespace tauguard::robot
