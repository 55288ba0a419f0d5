// Documented default parameters of the detector for the PUMA 560 (robot 'puma560') after
// the thesis's Chapter 5 simulation: K_I = 20, time-variant thresholds (eq. 5.33) with
// Table 5.3 and the constant thresholds of section 5.4.1 on joints 1-3, the friction of
// robots/puma560.yaml (LuGre on joints 1-3, ASSUMED parameters, see that file).
//
//   kPuma560Defaults     Parameters<6>;   kPuma560FixedConfig   its fixed-point quantisation
#pragma once

#include "detector/config.hpp"
#include "detector/defaults/monitor_limits.hpp"
#include "detector/parameters.hpp"
#include "filters/butterworth5_20hz_1khz.hpp"
#include "puma560/puma560_model.hpp"

namespace tauguard::detector::defaults {

constexpr Parameters<6> puma560_parameters() {
  namespace gen = ::tauguard::generated::puma560;
  Parameters<6> p;
  p.sample_time = 1e-3;  // ASSUMED: the thesis does not state the simulation's step
  p.velocity_filter = ::tauguard::generated::filters::kButterworth5_20Hz1Khz;
  p.acceleration_filter = ::tauguard::generated::filters::kButterworth5_20Hz1Khz;
  p.has_torque_sensors = false;
  constexpr double kAlpha[3] = {0.2212, 0.3653, 0.2311};  // Table 5.3
  constexpr double kGamma[3] = {-0.0456, -0.036, -0.078};
  constexpr double kEpsFr[3] = {-1.74, 1.98, 0.29};
  constexpr double kBeta[3] = {0.95, 2.6, 0.45};  // section 5.4.1, N m
  for (int j = 0; j < 6; ++j) {
    p.observer_gain[j] = 20.0;
    if (gen::kHasLuGre[j]) {
      p.motor_friction[j] = {.kind = FrictionKind::kLuGre,
                             .viscous = 0,
                             .sigma0 = gen::kLuGreSigma0[j],
                             .sigma1 = gen::kLuGreSigma1[j],
                             .sigma2 = gen::kLuGreSigma2[j],
                             .fc = gen::kLuGreCoulomb[j],
                             .fs = gen::kLuGreStiction[j],
                             .alpha = gen::kLuGreStribeckVelocity[j] > 0 ? 1.0 / gen::kLuGreStribeckVelocity[j] : 0.0};
    } else {
      p.motor_friction[j] = {.kind = FrictionKind::kCoulombViscous,
                             .coulomb_plus = gen::kCoulombPositive[j],
                             .coulomb_minus = gen::kCoulombNegative[j],
                             .viscous = gen::kViscous[j],
                             .deadband = 0.01};
    }
    if (j < 3) {  // the thesis evaluates joints 1-3 only (no wrist friction data)
      p.enabled[static_cast<int>(Family::kConstant)][j] = true;
      p.constant_beta[j] = kBeta[j];
      p.enabled[static_cast<int>(Family::kTimeVariant)][j] = true;
      p.tv_alpha[j] = kAlpha[j];
      p.tv_gamma[j] = kGamma[j];
      p.tv_eps_fr[j] = kEpsFr[j];
    }
    p.model_band_constant[j] = 1.0;  // ASSUMED, disabled by default
  }
  set_monitor_limits(p, gen::kPositionMin, gen::kPositionMax, gen::kTorqueLimit, gen::kVelocityLimit,
                     gen::kAccelerationLimit);
  p.combination = Combination::kAny;
  return p;
}

inline constexpr Parameters<6> kPuma560Defaults = puma560_parameters();
inline constexpr Config<FixedArith, 6> kPuma560FixedConfig = quantize<FixedArith>(kPuma560Defaults);

}  // namespace tauguard::detector::defaults
