// Trajectory files (YAML, format tauguard-trajectory-1; see README.md for the fields). A
// file names one kind (via_points, random_quintic, sweep or fourier) and carries that kind's section.
// Joints are numbered from 1 in files (as in the thesis and the robot files) and from 0 in
// C++. Every error names the file, the line, the field and the value.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "motion/trajectory.hpp"
#include "robot/description.hpp"

namespace tauguard::sim {

class TrajectoryFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The robot gives the joint count every position list must have, the limits random
// trajectories are drawn in, and the name an optional `robot:` field must match.
std::unique_ptr<Trajectory> load_trajectory(const std::string& path, const robot::RobotDescription& robot);
std::unique_ptr<Trajectory> load_trajectory_string(const std::string& text, const std::string& name_for_errors,
                                                   const robot::RobotDescription& robot);

}  // namespace tauguard::sim
