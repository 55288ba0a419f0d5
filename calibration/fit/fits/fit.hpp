// The fits of section 5.3.3 on collision-free replays (docs/calibration.md derives them):
//   constant      beta_j = (1 + margin) max_k |r_j[k]|                          (eq. 5.32)
//   time-variant  r_j[k] = gamma_j h_j[k] + theta_j x_j[k] + e_j[k], least squares in
//                 (gamma_j, theta_j); x_j = K_I/(s+K_I) tau_fr (theta = eps_fr, eq. 5.33) or
//                 -K_I/(s+K_I) sgn(qd) (theta = C, eq. 5.39); then alpha_j is the smallest
//                 half-width that covers the fit's error, times (1 + margin).
//   velocity-based gamma, gamma_s and the velocity tables (eq. 4.45, 4.46, 4.21):
//                 fits/velocity_fit.hpp.
//   model-based   c_j = max(0, max_k ((1 + margin) |tau_c,j[k]| - B_gen,j[k])), the band's
//                 per-joint constant of eq. 3.36 (fits/model_based_fit.cpp), from replays
//                 made with ReplayOptions::model_based.
// A parameter whose regressor the logs do not excite keeps the robot's default, with a
// warning naming the joint and the parameter. A joint the logs hold still (its angle spans
// less than min_motion_rad) has its friction term left at the default; with
// held_joints = kDefaultsOnR it has no fitted band on the motor-torque residual r at all
// (constant, time-variant, velocity-based): where r carries no noise floor, a held joint's
// r shows none of the link-side friction the observer on r does not model, which the joint
// holds, up to its Coulomb level, as soon as it is pushed, so a band fitted to it is as
// narrow as the standing joint's model error (docs/calibration.md, "Held joints"). Its
// bands on r_s, whose collision-free extreme at rest is the torque sensor's noise, bias and
// hysteresis, and the model-based band are fitted as for any joint.
#pragma once

#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "tauguard/formats/calibration/calibration.hpp"
#include "tauguard/calibration/fit/fits/velocity_fit.hpp"
#include "tauguard/calibration/fit/replay/replay.hpp"

namespace tauguard::calibration {

enum class TvVariant { kAuto, kEpsFr, kLwr };
// A held joint's bands on r: fitted like any joint's (the friction term at its default), or
// left at the robot's defaults (--held-joints defaults).
enum class HeldJoints { kFit, kDefaultsOnR };

struct FitOptions {
  double margin = 0.1;          // added to the covering beta and alpha: 10 %
  // Per-family margins that replace `margin` for that family ("constant", "constant_sensor",
  // "time_variant", "velocity", "velocity_sensor"): a study that widens each family until
  // it is free of false alarms on validation data needs them apart.
  std::map<std::string, double> family_margin;
  double margin_for(const std::string& family) const {
    const auto it = family_margin.find(family);
    return it == family_margin.end() ? margin : it->second;
  }
  double min_motion_rad = 0.02; // a joint whose angle spans less is held: no friction term
  HeldJoints held_joints = HeldJoints::kFit;
  double min_h_range_Nm = 0.01; // h spanning less cannot separate gamma from alpha
  double max_correlation = 0.999;  // |corr(h, x)| above: gamma and theta are not separable
  TvVariant variant = TvVariant::kAuto;  // auto: eq. 5.39 if the robot's defaults use it anywhere
  std::vector<int> joints;      // 0-based joints to fit; empty: all
  // Families to fit (band_name()s); empty: all. The others are left out of the calibration,
  // so the robot's defaults stay in force for them.
  std::set<std::string> families;
  bool fits_family(const std::string& family) const { return families.empty() || families.count(family) != 0; }
  VelocityFitOptions velocity;  // bins and the problem of the velocity-based fit
};

struct JointFit {
  int joint = 0;  // 0-based
  bool fitted = false;  // in FitOptions::joints
  double motion_rad = 0;  // the span of its angle over the training logs (fit() sets it first)
  // motion_rad < FitOptions::min_motion_rad with HeldJoints::kDefaultsOnR: no band on r fitted
  bool held = false;
  std::array<bool, kNumBands> family_fitted{true, true, true, true, true, true};  // FitOptions::families, by Band
  double r_peak = 0, beta = 0;       // max |r|, and beta = (1 + margin) r_peak
  bool has_sensor = false;
  double r_s_peak = 0, beta_s = 0;
  bool lwr = false;                  // eq. 5.39 (theta = C) instead of 5.33 (theta = eps_fr)
  double gamma = 0, theta = 0;       // fitted or the defaults'
  bool gamma_fitted = false, theta_fitted = false;
  double error_rms = 0;              // rms of e = r - gamma h - theta x
  double alpha_cover = 0, alpha = 0; // max |e|, and alpha = (1 + margin) alpha_cover
  long samples = 0;
  VelocityJointFit velocity;         // the velocity-based families (r and, with sensors, r_s)
  bool model_based_fitted = false;   // the replays had the model-based band
  double tau_c_peak = 0;             // max |tau_c|
  double model_band_constant = 0;    // the fitted constant c_j (>= 0)
};

// Whether the fit gives this joint the band (fitted joint, a fitted family, and not a band on
// r of a held joint); the margin choice and the reports look only at those.
bool fits_band(const JointFit& joint, Band band);

struct FitResult {
  std::vector<JointFit> joints;
  VelocityBins velocity_bins;  // the layout the velocity tables were fitted on
  std::vector<std::string> warnings;
};

// The fits over every training replay (each started at its own t = 0).
FitResult fit(const std::vector<Series>& training, const RobotDefaults& defaults, const FitOptions& options);

// The calibration file's content from a fit: fitted joints only, values as fitted.
Calibration make_calibration(const FitResult& fit, const RobotDefaults& defaults, double control_period_s,
                             const std::vector<double>& observer_gain, double margin);

// How a replay with the calibration in force sits in its bands, per joint and band.
struct BandCheck {
  double peak_ratio = 0;  // max_k |x - centre| / half-width: above 1 is outside
  long outside = 0;       // cycles outside the band (the detector's crossing rule)
  long cycles = 0;
};
// [joint][band]; the residual is r, or r_s for constant_sensor and velocity_sensor (those
// are left empty without torque sensors).
std::vector<std::vector<BandCheck>> check_bands(const Series& replayed);

}  // namespace tauguard::calibration
