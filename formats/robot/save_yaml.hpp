// Writing a robot description as a tauguard YAML file (tauguard-robot-1), the writer beside
// load_yaml (docs/layout.md, "One home per format"). For descriptions made in code, such as
// the random arms of the scaling benchmark (tests/benchmarks/make_random_arm.cpp).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "tauguard/formats/robot/description.hpp"

namespace tauguard::robot {

// Writes `robot` (convention modified_dh or standard_dh) with every number in full precision
// (%.17g), so that load_yaml reads back the same description. The DH parameters are read
// back from each joint's pre and post transforms, which must have the shape load_yaml gives
// them (standard: Rz(offset), then Tz(d) Tx(a) Rx(alpha); modified: Rx(alpha) Tx(a) Rz(offset),
// then Tz(d)); axis z. Throws DescriptionError naming the joint when they do not, for a URDF
// description and for an identified model. `comment_lines` go first, each behind '# '.
void write_yaml(std::ostream& out, const RobotDescription& robot, const std::vector<std::string>& comment_lines);
void save_yaml(const std::string& path, const RobotDescription& robot, const std::vector<std::string>& comment_lines);

}  // namespace tauguard::robot
