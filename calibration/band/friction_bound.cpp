#include "tauguard/calibration/band/friction_bound.hpp"

#include <algorithm>
#include <cmath>

namespace tauguard::calibration::band {

FrictionBound::FrictionBound(const robot::RobotDescription& robot, const FrictionBoundSettings& s)
    : s_(s), bound_(static_cast<std::size_t>(robot.dof()), 0.0) {
  for (const auto& j : robot.joints) friction_.push_back(j.friction);
}

void FrictionBound::add(const double* qd_true, const double* qd_hat) {
  const double u = s_.relative_uncertainty;
  for (std::size_t j = 0; j < friction_.size(); ++j) {
    const robot::Friction& f = friction_[j];
    const double v_hat = qd_hat[j];
    const double coulomb_model = v_hat > s_.deadband ? f.coulomb_pos : (v_hat < -s_.deadband ? f.coulomb_neg : 0.0);
    const double model = coulomb_model + f.viscous * v_hat;
    const double v = qd_true[j];
    double lo = 0, hi = 0;
    if (v > 0) {
      lo = (1 - u) * (f.coulomb_pos + f.viscous * v);
      hi = (1 + u) * (f.coulomb_pos + f.viscous * v);
    } else if (v < 0) {
      lo = (1 + u) * (f.coulomb_neg + f.viscous * v);
      hi = (1 - u) * (f.coulomb_neg + f.viscous * v);
    } else {
      lo = (1 + u) * f.coulomb_neg;
      hi = (1 + u) * f.coulomb_pos;
    }
    bound_[j] = std::max({bound_[j], std::abs(hi - model), std::abs(lo - model)});
  }
}

}  // namespace tauguard::calibration::band
