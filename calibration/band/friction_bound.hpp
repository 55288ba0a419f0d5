// The |tau~_fr| term of eq. 3.36's constant: how far the detector's friction estimate (the
// Coulomb/viscous model of eq. 2.7, 2.8 evaluated at the ESTIMATED velocity, zero inside
// its dead band) can be from the true friction at the TRUE velocity, when every friction
// parameter of the robot description is known only to a relative uncertainty u:
//   true friction at qd > 0: in [(1-u) C+ + (1-u) b qd, (1+u) C+ + (1+u) b qd], at qd < 0 likewise
//   with C-, at qd = 0 (rest, stiction assumed no larger than Coulomb): in [(1+u) C-, (1+u) C+].
// The bound per joint is the largest distance of the model value from either end, over the
// compared samples of the trajectories. What it cannot see, and is therefore assumed: the
// friction law itself (Stribeck, LuGre pre-sliding, temperature), which the user adds to B_d.
#pragma once

#include <vector>

#include "tauguard/formats/robot/description.hpp"

namespace tauguard::calibration::band {

struct FrictionBoundSettings {
  double relative_uncertainty = 0.1;  // u
  double deadband = 0.01;             // rad/s, as the shipped detector defaults
};

class FrictionBound {
 public:
  FrictionBound(const robot::RobotDescription& robot, const FrictionBoundSettings& s);
  void add(const double* qd_true, const double* qd_hat);
  const std::vector<double>& bound() const { return bound_; }  // N m, per joint

 private:
  std::vector<robot::Friction> friction_;
  FrictionBoundSettings s_;
  std::vector<double> bound_;
};

}  // namespace tauguard::calibration::band
