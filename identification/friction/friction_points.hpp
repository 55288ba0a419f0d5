// Friction from constant-velocity sweeps (Section 2.2.2, Tables 2.2 and 2.3): one joint
// moves alone at a set of constant speeds in both directions; on each cruise the joint's
// torque less the rigid-body model's (gravity, and the other terms, which vanish at
// constant velocity of one joint) is its friction at that velocity. Averaging over the
// cruise turns a plateau into one point (v, tau_f) of the friction curve.
#pragma once

#include <vector>

#include "tauguard/identification/data/log_samples.hpp"
#include "tauguard/identification/model/robot_model.hpp"

namespace tauguard::identification {

struct FrictionPoint {
  double velocity = 0;  // rad/s, signed
  double torque = 0;    // N m, mean friction torque over the plateau
  int samples = 0;
};

struct PlateauDetection {
  double min_speed = 0.02;           // rad/s: slower windows are not plateaus
  double velocity_tolerance = 0.03;  // |qd - plateau mean| / |mean| allowed inside a plateau
  double min_duration_s = 0.2;       // shorter runs are blends, not cruises
};

// The plateaus of `joint` (0-based) in prepared samples: maximal runs of samples whose
// velocity stays within the tolerance of the run's first value, long enough; each gives
// its mean velocity and mean tau_j - ID_j(q, qd, qdd) of the robot's shipped model.
std::vector<FrictionPoint> sweep_friction_points(const RobotModel& robot, const Samples& samples, int joint,
                                                 const PlateauDetection& options = {});

}  // namespace tauguard::identification
