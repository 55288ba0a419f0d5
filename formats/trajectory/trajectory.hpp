// What every trajectory gives the controller: the reference joint position, velocity and
// acceleration at a time. Trajectories are immutable after construction, so one object can
// be sampled from anywhere (controller, recorder, limit check) in any order.
#pragma once

#include "tauguard/formats/common/vectors.hpp"

namespace tauguard::sim {

struct Reference {
  Vec q;    // rad
  Vec qd;   // rad/s
  Vec qdd;  // rad/s^2
};

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  // Defined for every t: before 0 and after duration() a trajectory holds its end points at
  // rest, so a scene may run longer than its trajectory.
  virtual Reference at(double t) const = 0;
  virtual double duration() const = 0;  // s
  virtual int dof() const = 0;
};

}  // namespace tauguard::sim
