// The shipped robot descriptions, by name, and a pattern-free twin of a description with
// known zeros (its links rebuilt from the zeroed classical parameters) for KDL.
#pragma once

#include <string>

#include "tauguard/formats/robot/description.hpp"

namespace tauguard::test {

std::string source_path(const std::string& relative);  // inside the source tree
// A robot's generated file, "<robot>/<robot>_model.cpp", in the build's
// <build>/generated/robots/ (toolchain/cmake/TauguardRobots.cmake).
std::string generated_robot_path(const std::string& relative);
robot::RobotDescription shipped_robot(const std::string& name);  // robots/<name>.yaml
robot::RobotDescription without_known_zeros(const robot::RobotDescription& robot);

}  // namespace tauguard::test
