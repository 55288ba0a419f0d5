// Trajectory files (YAML, format tauguard-trajectory-1; see README.md for the fields). A
// file names one kind (via_points, random_quintic, sweep or fourier) and carries that kind's section.
// Joints are numbered from 1 in files (as in the thesis and the robot files) and from 0 in
// C++. Every error names the file, the line, the field and the value.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "tauguard/formats/robot/description.hpp"
#include "tauguard/formats/trajectory/fourier.hpp"
#include "tauguard/formats/trajectory/random_quintic.hpp"
#include "tauguard/formats/trajectory/trajectory.hpp"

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

// The writers: a file of one kind for the robot named, its comment first (one line, "# "
// added), numbers with 17 significant digits so that the file reads back to the same
// trajectory. Joints of `dof` (the start and q0 lists hold every joint).
std::string random_quintic_file(const std::string& robot_name, int dof, const RandomQuinticOptions& options,
                                const std::string& comment);
std::string fourier_file(const std::string& robot_name, int dof, const FourierOptions& options, const std::string& comment);

}  // namespace tauguard::sim
