// Fits to the friction points of one joint:
// - Coulomb and viscous, tau_f = C+ + Fv v for v > 0 and C- + Fv v for v < 0 (C+ and C- as
//   separate parameters, the asymmetry of Tables 2.2 and 2.3; Fv shared), linear least
//   squares with standard errors;
// - LuGre's static part, the Stribeck curve tau_ss(v) = sgn(v) (Fc + (Fs - Fc)
//   exp(-(v / vs)^2)) + sigma2 v (Coulomb level Fc, static level Fs, Stribeck velocity vs,
//   viscous sigma2), by Levenberg-Marquardt (Eigen's unsupported module), started from the
//   Coulomb-viscous fit.
#pragma once

#include <vector>

#include "tauguard/identification/friction/friction_points.hpp"

namespace tauguard::identification {

struct CoulombViscousFit {
  double coulomb_positive = 0, coulomb_negative = 0, viscous = 0;
  double se_coulomb_positive = 0, se_coulomb_negative = 0, se_viscous = 0;
  double residual_rms = 0;
};

// std::invalid_argument unless there are points of both signs and at least 4 in all.
CoulombViscousFit fit_coulomb_viscous(const std::vector<FrictionPoint>& points);

struct StribeckFit {
  double coulomb = 0;             // Fc, N m
  double stiction = 0;            // Fs, N m (the static / breakaway level)
  double stribeck_velocity = 0;   // vs, rad/s
  double viscous = 0;             // sigma2, N m s/rad
  double residual_rms = 0;
  int iterations = 0;
  bool converged = false;
};

double stribeck_torque(const StribeckFit& f, double v);

// std::invalid_argument for fewer than 5 points; std::runtime_error when the minimiser fails
// (the data show no Stribeck dip: use the Coulomb-viscous fit).
StribeckFit fit_stribeck(const std::vector<FrictionPoint>& points);

}  // namespace tauguard::identification
