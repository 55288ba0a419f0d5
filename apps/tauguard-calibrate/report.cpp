#include "tauguard/apps/tauguard-calibrate/report.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace tauguard::calibration {
namespace {

std::string f(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

// Over a set of logs: the largest peak ratio and the cycles outside of all cycles.
BandCheck combined(const std::vector<LogCheck>& logs, int joint, int band) {
  BandCheck c;
  for (const LogCheck& l : logs) {
    const BandCheck& b = l.bands[static_cast<std::size_t>(joint)][static_cast<std::size_t>(band)];
    c.peak_ratio = std::max(c.peak_ratio, b.peak_ratio);
    c.outside += b.outside;
    c.cycles += b.cycles;
  }
  return c;
}

}  // namespace

std::vector<BandCheckRecord> check_records(const FitResult& fit, const std::vector<LogCheck>& training,
                                           const std::vector<LogCheck>& evaluation) {
  std::vector<BandCheckRecord> out;
  for (const auto* set : {&training, &evaluation}) {
    if (set->empty()) continue;
    for (const JointFit& j : fit.joints) {
      for (const Band band : kBandOrder) {
        const int b = static_cast<int>(band);
        if (!fits_band(j, band)) continue;
        const BandCheck c = combined(*set, j.joint, b);
        out.push_back({set == &training ? "training" : "evaluation", j.joint + 1, band_name(band),
                       c.peak_ratio, c.outside, c.cycles});
      }
    }
  }
  return out;
}

std::string fit_table(const FitResult& fit, const std::vector<LogCheck>& training, const std::vector<LogCheck>& evaluation) {
  std::string t = "| joint | family | fitted | train peak/band | train outside | eval peak/band | eval outside (cycles) |\n"
                  "|---|---|---|---|---|---|---|\n";
  for (const JointFit& j : fit.joints) {
    if (!j.fitted) continue;
    for (const Band band : kBandOrder) {
      const int b = static_cast<int>(band);
      if (!fits_band(j, band)) continue;  // e.g. a held joint's bands on r (its warning says so)
      std::string values;
      if (band == Band::kConstant) {
        values = "beta " + f("%.4f", j.beta) + " (max |r| " + f("%.4f", j.r_peak) + ")";
      } else if (band == Band::kConstantSensor) {
        if (!j.has_sensor) continue;
        values = "beta_s " + f("%.4f", j.beta_s) + " (max |r_s| " + f("%.4f", j.r_s_peak) + ")";
      } else if (band == Band::kModelBased) {
        if (!j.model_based_fitted) continue;
        values = "constant " + f("%.4f", j.model_band_constant) + " (max |tau_c| " + f("%.4f", j.tau_c_peak) + ")";
      } else if (band == Band::kVelocity || band == Band::kVelocitySensor) {
        const bool on_s = band == Band::kVelocitySensor;
        const VelocityFamilyFit& v = on_s ? j.velocity.sensor : j.velocity.motor;
        if (!v.fitted) continue;
        values = std::string(on_s ? "gamma_s " : "gamma ") + f("%.5g", v.gamma) + (v.gamma_fitted ? "" : " (default)") +
                 (j.velocity.combined ? " (combined, eq. 4.21)" : "") + ", " + std::to_string(j.velocity.bins_filled) +
                 " bins (" + std::to_string(j.velocity.bins_sparse) + " sparse merged), qd " + f("%.2f", j.velocity.qd_low) +
                 " to " + f("%.2f", j.velocity.qd_high) + ", half-width " + f("%.4f", v.half_min) + " to " + f("%.4f", v.half_max) +
                 ", rms e " + f("%.4f", v.error_rms);
      } else {
        values = "alpha " + f("%.4f", j.alpha) + " (cover " + f("%.4f", j.alpha_cover) + "), gamma " + f("%.5g", j.gamma) +
                 (j.gamma_fitted ? "" : " (default)") + ", " + (j.lwr ? "C " : "eps_fr ") + f("%.4g", j.theta) +
                 (j.theta_fitted ? "" : " (default)") + ", rms e " + f("%.4f", j.error_rms);
      }
      const BandCheck tr = combined(training, j.joint, b);
      std::string eval_peak = "-", eval_out = "-";
      if (!evaluation.empty()) {
        const BandCheck ev = combined(evaluation, j.joint, b);
        eval_peak = f("%.3f", ev.peak_ratio);
        eval_out = std::to_string(ev.outside) + " of " + std::to_string(ev.cycles);
      }
      t += "| " + std::to_string(j.joint + 1) + " | " + band_name(band) + " | " + values + " | " + f("%.3f", tr.peak_ratio) +
           " | " + std::to_string(tr.outside) + " | " + eval_peak + " | " + eval_out + " |\n";
    }
  }
  return t;
}

std::string velocity_defaults_table(const FitResult& fit, const RobotDefaults& defaults) {
  std::string t = "Velocity-based gamma (eq. 4.25, 4.27) against the robot's defaults (for lwr4: the thesis's Table 4.2, "
                  "gamma = gamma_s):\n\n| joint | gamma fitted | gamma_s fitted | gamma default | gamma_s default | "
                  "tau_fme range (N m) | tau_sfe range (N m) |\n|---|---|---|---|---|---|---|\n";
  const auto range = [](const VelocityFamilyFit& v) {
    if (!v.fitted) return std::string("-");
    const auto [lo, hi] = std::minmax_element(v.model_error.begin(), v.model_error.end());
    return f("%.4f", *lo) + " to " + f("%.4f", *hi);
  };
  bool any = false;
  for (const JointFit& j : fit.joints) {
    if (!j.fitted || !j.velocity.fitted) continue;
    any = true;
    const JointCalibration& d = defaults.joints[static_cast<std::size_t>(j.joint)];
    const double g = d.number(detector::families::Velocity::kName, "gamma").value_or(0);
    const double gs = d.number(detector::families::VelocitySensor::kName, "gamma").value_or(0);
    const VelocityJointFit& v = j.velocity;
    t += "| " + std::to_string(j.joint + 1) + " | " + f("%.4g", v.motor.gamma) + " | " +
         (v.sensor.fitted ? f("%.4g", v.sensor.gamma) : std::string("-")) + " | " + f("%.4g", g) + " | " + f("%.4g", gs) + " | " +
         range(v.motor) + " | " + range(v.sensor) + " |\n";
  }
  return any ? t : std::string();
}

std::string defaults_table(const FitResult& fit, const RobotDefaults& defaults) {
  std::string t = "Fitted against the robot's defaults (robots/" + defaults.robot +
                  "_detector.yaml, which name their sources: for the shipped robots, the thesis's tables):\n\n"
                  "| joint | alpha fitted | alpha default | gamma fitted | gamma default | eps_fr or C fitted | "
                  "eps_fr or C default | beta fitted | beta default | alpha/beta fitted | alpha/beta default |\n"
                  "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const JointFit& j : fit.joints) {
    if (!j.fitted || j.held) continue;  // a held joint's alpha and beta are the defaults'
    const JointCalibration& d = defaults.joints[static_cast<std::size_t>(j.joint)];
    const char* tv_name = detector::families::TimeVariant::kName;
    const double a = d.number(tv_name, "alpha").value_or(0), g = d.number(tv_name, "gamma").value_or(0);
    const double b = d.number(detector::families::Constant::kName, "beta").value_or(0);
    const double th = d.number(tv_name, j.lwr ? "C" : "eps_fr").value_or(0);
    const std::string name = j.lwr ? "C " : "eps_fr ";
    const bool tv = fits_band(j, Band::kTimeVariant), cst = fits_band(j, Band::kConstant);
    const auto fitted = [](bool on, const std::string& text) { return on ? text : std::string("-"); };
    t += "| " + std::to_string(j.joint + 1) + " | " + fitted(tv, f("%.4f", j.alpha)) + " | " + f("%.4f", a) + " | " +
         fitted(tv, f("%.4g", j.gamma)) + " | " + f("%.4g", g) + " | " + fitted(tv, name + f("%.4g", j.theta)) + " | " + name +
         f("%.4g", th) + " | " + fitted(cst, f("%.4f", j.beta)) + " | " + f("%.4f", b) + " | " +
         fitted(tv && cst, f("%.3f", j.beta > 0 ? j.alpha / j.beta : 0)) + " | " + (b > 0 ? f("%.3f", a / b) : std::string("-")) +
         " |\n";
  }
  return t;
}

}  // namespace tauguard::calibration
