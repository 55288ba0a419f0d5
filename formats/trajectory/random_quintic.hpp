// Random rest-to-rest quintic segments between random set points, the excitation of the
// thesis's Chapters 3 and 4 ("fifth-order polynomial trajectories between random set
// points"). Each segment draws a new set point for every moving joint, uniform inside the
// joint's position limits shrunk by a margin, and lasts just long enough that every moving
// joint's quintic peaks (15D/(8T), 10D/(sqrt(3)T^2)) stay within speed_fraction of its
// velocity and acceleration limits. The last segment ends exactly at the total duration
// (stretched, or with its set points pulled towards the previous ones so that it fits).
// The other joints are held at their start position throughout.
#pragma once

#include <cstdint>
#include <vector>

#include "tauguard/formats/trajectory/trajectory.hpp"
#include "tauguard/formats/trajectory/via_points.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::sim {

struct RandomQuinticOptions {
  std::uint64_t seed = 0;
  double duration = 0;            // s, total, > 0
  std::vector<int> moving_joints; // 0-based joint indices, distinct, at least one
  Vec start;                      // rad, every joint; the held joints stay here. Empty: zeros
  double margin = 0;              // rad, taken off both ends of every moving joint's range
  double speed_fraction = 0.5;    // of the velocity and acceleration limits, in (0, 1]
  double min_segment = 0.5;       // s: no segment is shorter (a short hop is not excitation)
};

class RandomQuinticTrajectory final : public Trajectory {
 public:
  // limits: one per joint (the robot's dof). Throws std::invalid_argument naming the option
  // and value that is wrong (empty shrunk range, start outside the limits, ...).
  RandomQuinticTrajectory(const std::vector<robot::JointLimits>& limits, const RandomQuinticOptions& options);

  Reference at(double t) const override { return path_.at(t); }
  double duration() const override { return path_.duration(); }
  int dof() const override { return path_.dof(); }

  // The set points and their times (the first is the start at t = 0).
  const ViaPointTrajectory& set_points() const { return path_; }

 private:
  ViaPointTrajectory path_;
};

// The limits of every joint of a description, in joint order.
std::vector<robot::JointLimits> joint_limits(const robot::RobotDescription& robot);

}  // namespace tauguard::sim
