// A trajectory against a robot's joint limits, sampled on a dense grid: the check behind the
// findings on the thesis's Tables 5.1 and 5.8 (host_sim/trajectories/) and a guard a scene
// can run before simulating. Sampling, not closed forms, so it works for every Trajectory.
#pragma once

#include <string>
#include <vector>

#include "tauguard/formats/trajectory/trajectory.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::sim {

struct JointLimitUse {
  double q_min = 0, q_max = 0;  // rad, over the trajectory
  double qd_peak = 0;           // rad/s, max |qd|
  double qdd_peak = 0;          // rad/s^2, max |qdd|
  bool position_ok = true, velocity_ok = true, acceleration_ok = true;
};

struct LimitReport {
  std::vector<JointLimitUse> joints;
  std::vector<std::string> violations;  // one line per exceeded limit, e.g. "joint 2: ..."
  bool ok() const { return violations.empty(); }
};

// Samples [0, duration] every dt (and the end). Joints are named 1-based in the messages,
// as in the thesis and the robot files. limits.size() must equal trajectory.dof().
LimitReport check_limits(const Trajectory& trajectory, const std::vector<robot::JointLimits>& limits,
                         double dt = 1e-3);

}  // namespace tauguard::sim
