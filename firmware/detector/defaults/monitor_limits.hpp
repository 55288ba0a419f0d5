// The monitors' plausibility limits of the shipped defaults, from the robot file's limits
// (emitted into the generated model header): 2 degrees beyond the joint limits, 1.5 times
// the torque limits, and the model's declared velocity and acceleration ranges (beyond
// them the generated fixed-point code would clamp its inputs).
#pragma once

#include "detector/parameters.hpp"

namespace tauguard::detector::defaults {

inline constexpr double kPositionMargin = 0.035;  // rad, 2 degrees
inline constexpr double kTorqueFactor = 1.5;

template <int N>
constexpr void set_monitor_limits(Parameters<N>& p, const double (&position_min)[N], const double (&position_max)[N],
                                  const double (&torque)[N], const double (&velocity)[N],
                                  const double (&acceleration)[N]) {
  for (int j = 0; j < N; ++j) {
    p.position_min[j] = position_min[j] - kPositionMargin;
    p.position_max[j] = position_max[j] + kPositionMargin;
    p.motor_torque_max[j] = kTorqueFactor * torque[j];
    p.sensor_torque_max[j] = kTorqueFactor * torque[j];
    p.velocity_max[j] = velocity[j];
    p.acceleration_max[j] = acceleration[j];
  }
}

}  // namespace tauguard::detector::defaults
