// Documented default parameters of the detector for the KUKA LWR IV+ (robot 'lwr4'), from
// the thesis's tables and the robot file; every value says where it comes from. They are a
// starting point to calibrate from (issue 6's tools fit beta, alpha, gamma, C and the
// velocity tables to a particular robot), not a calibration.
//
//   kLwr4Defaults        Parameters<7> (SI doubles, constexpr)
//   kLwr4FixedConfig     its quantisation for the fixed-point detector, made by the
//                        compiler (no floating point reaches the MCU build)
#pragma once

#include "detector/config.hpp"
#include "detector/defaults/monitor_limits.hpp"
#include "detector/parameters.hpp"
#include "filters/butterworth5_20hz_1khz.hpp"
#include "lwr4/lwr4_model.hpp"

namespace tauguard::detector::defaults {

constexpr Parameters<7> lwr4_parameters() {
  namespace gen = ::tauguard::generated::lwr4;
  Parameters<7> p;
  p.sample_time = 1e-3;  // FRI at 1 kHz
  p.velocity_filter = ::tauguard::generated::filters::kButterworth5_20Hz1Khz;  // Chapter 3
  p.acceleration_filter = ::tauguard::generated::filters::kButterworth5_20Hz1Khz;
  p.has_torque_sensors = true;  // the LWR measures the joint torque of every joint
  // Thesis Table 2.3: link-side Coulomb friction C_L (tau_fr,L = C_L sgn(qd)).
  constexpr double kLinkCoulomb[7] = {0.9661, 0.4561, 0.9952, 0.8136, 0.2805, 0.1313, 0.1865};
  // Table 5.7 (joints 1-3): alpha, gamma, C of eq. 5.39 and the constant beta of eq. 5.32.
  constexpr double kAlpha[3] = {2.0137, 1.8727, 2.3715};
  constexpr double kGamma[3] = {0.0020, 5.0523e-4, 0.0521};
  constexpr double kC[3] = {0.2678, 0.5654, 0.4367};
  constexpr double kBeta[3] = {2.5662, 2.4758, 2.8413};
  for (int j = 0; j < 7; ++j) {
    p.observer_gain[j] = 20.0;  // K_I of Chapter 5
    // Table 2.2 (via robots/lwr4.yaml): effective motor-side Coulomb C+ and C-.
    p.motor_friction[j] = {.kind = FrictionKind::kCoulombViscous,
                           .coulomb_plus = gen::kCoulombPositive[j],
                           .coulomb_minus = gen::kCoulombNegative[j],
                           .viscous = gen::kViscous[j],
                           .deadband = 0.01};
    p.link_friction[j] = {.kind = FrictionKind::kCoulombViscous,
                          .coulomb_plus = kLinkCoulomb[j],
                          .coulomb_minus = -kLinkCoulomb[j],
                          .deadband = 0.01};
    // Constant thresholds on every joint: Table 5.7's beta for joints 1-3; ASSUMED 2.5 N m
    // for joints 4-7, which the thesis's experiments kept at rest.
    p.enabled[static_cast<int>(Family::kConstant)][j] = true;
    p.constant_beta[j] = j < 3 ? kBeta[j] : 2.5;
    p.constant_sensor_beta[j] = p.constant_beta[j];
    // Time-variant thresholds, LWR variant (eq. 5.39), on joints 1-3 (Table 5.7).
    if (j < 3) {
      p.enabled[static_cast<int>(Family::kTimeVariant)][j] = true;
      p.tv_lwr_variant[j] = true;
      p.tv_alpha[j] = kAlpha[j];
      p.tv_gamma[j] = kGamma[j];
      p.tv_lwr_c[j] = kC[j];
    }
    // Velocity-based thresholds: gamma = gamma_s from Table 4.2; the tables (Fig. 4.4) are
    // not given as numbers, so the family stays disabled until calibrated.
    constexpr double kVelocityGamma[7] = {0.002, 5.06e-4, 0.005, 0.001, -0.0054, 0.0188, -0.0592};
    p.velocity_gamma[j] = kVelocityGamma[j];
    p.velocity_sensor_gamma[j] = kVelocityGamma[j];
    // Model-based: the generated band plus an ASSUMED 0.5 N m for |tau_L err| + |tau_fr err|
    // + B_d; disabled by default (its generated band is the most expensive part of a step).
    p.model_band_constant[j] = 0.5;
  }
  // Section 3.6.2: the LWR's joint torque sensors give the tau_L of eq. 3.16 (the motor
  // torque would add the rotor inertia and the motor-side friction to the estimate's error).
  p.model_based_uses_sensor = true;
  set_monitor_limits(p, gen::kPositionMin, gen::kPositionMax, gen::kTorqueLimit, gen::kVelocityLimit,
                     gen::kAccelerationLimit);
  p.combination = Combination::kAny;
  return p;
}

inline constexpr Parameters<7> kLwr4Defaults = lwr4_parameters();
inline constexpr Config<FixedArith, 7> kLwr4FixedConfig = quantize<FixedArith>(kLwr4Defaults);

}  // namespace tauguard::detector::defaults
