// Applying a calibration to the detector's parameters. Header-only so that host_sim and the
// replay apply it to their Parameters<N> the same way; the MCU build gets the same effect
// at compile time from the header that tauguard-calibrate --emit-header writes.
#pragma once

#include <cmath>
#include <cstddef>
#include <tuple>
#include <string>

#include "tauguard/firmware/detector/families/all.hpp"
#include "tauguard/firmware/detector/parameters.hpp"
#include "tauguard/formats/calibration/calibration.hpp"

namespace tauguard::calibration {

// Sets every fitted value; absent values keep what p has. Throws CalibrationError when the
// calibration is for another robot or joint count.
template <int N>
void apply_calibration(const Calibration& c, const std::string& robot, detector::Parameters<N>& p) {
  if (c.robot != robot) throw CalibrationError("the calibration is for robot '" + c.robot + "', not '" + robot + "'");
  if (static_cast<int>(c.joints.size()) != N) {
    throw CalibrationError("the calibration has " + std::to_string(c.joints.size()) + " joints, robot '" + robot +
                           "' has " + std::to_string(N));
  }
  // Every family's fitted values into its Parameters members (the family's description
  // names them: firmware/detector/families/).
  detector::for_each_family([&]<class F>() {
    const auto members = F::parameters(p);
    for (int j = 0; j < N; ++j) {
      const auto found = c.joints[static_cast<std::size_t>(j)].families.find(F::kName);
      if (found == c.joints[static_cast<std::size_t>(j)].families.end()) continue;
      const FamilyCalibration& k = found->second;
      detector::for_each_parameter_index<F>([&](auto index) {
        constexpr std::size_t i = decltype(index)::value;
        constexpr detector::ParamInfo info = F::kParams[i];
        auto& member = std::get<i>(members);
        if constexpr (info.kind == detector::ParamKind::kChoice) {
          if (const auto v = k.choices.find(info.name); v != k.choices.end()) member[j] = v->second;
        } else if constexpr (info.kind == detector::ParamKind::kTable) {
          if (!k.table) return;
          const FamilyCalibration::Table& t = *k.table;
          if (!c.velocity_bins || static_cast<int>(t.model_error.size()) != c.velocity_bins->count ||
              t.lower.size() != t.model_error.size() || t.upper.size() != t.model_error.size() ||
              c.velocity_bins->count > detector::kMaxVelocityBins) {
            throw CalibrationError("joint " + std::to_string(j + 1) + ": velocity tables do not match the calibration's velocity_bins");
          }
          for (std::size_t b = 0; b < t.model_error.size(); ++b) {
            member[j].model_error[b] = t.model_error[b];
            member[j].lower[b] = t.lower[b];
            member[j].upper[b] = t.upper[b];
          }
        } else {
          if (const auto v = k.numbers.find(info.name); v != k.numbers.end()) member[j] = v->second;
        }
      });
    }
  });
  // The tables index bins of this layout: it comes with them.
  if (c.velocity_bins) {
    p.velocity_bin_width = c.velocity_bins->width;
    p.velocity_bins = c.velocity_bins->count;
  }
}

// The fitted values are only valid at the sample time and observer gains they were fitted
// with (alpha and gamma scale with K_I, eq. 5.33), and velocity tables only on their bin
// layout: throws CalibrationError otherwise.
template <int N>
void check_calibration_matches(const Calibration& c, const detector::Parameters<N>& p) {
  const auto differs = [](double a, double b) { return std::fabs(a - b) > 1e-9 * std::fabs(b); };
  if (differs(p.sample_time, c.control_period_s)) {
    throw CalibrationError("the calibration was fitted at a control period of " + std::to_string(c.control_period_s) +
                           " s; the detector runs at " + std::to_string(p.sample_time) + " s");
  }
  if (c.velocity_bins && (p.velocity_bins != c.velocity_bins->count || differs(p.velocity_bin_width, c.velocity_bins->width))) {
    throw CalibrationError("the calibration's velocity tables have " + std::to_string(c.velocity_bins->count) + " bins of " +
                           std::to_string(c.velocity_bins->width) + " rad/s; the detector uses " + std::to_string(p.velocity_bins) +
                           " of " + std::to_string(p.velocity_bin_width));
  }
  for (int j = 0; j < N && j < static_cast<int>(c.observer_gain.size()); ++j) {
    if (differs(p.observer_gain[j], c.observer_gain[static_cast<std::size_t>(j)])) {
      throw CalibrationError("the calibration was fitted with K_I = " + std::to_string(c.observer_gain[static_cast<std::size_t>(j)]) +
                             " on joint " + std::to_string(j + 1) + "; the detector uses " + std::to_string(p.observer_gain[j]));
    }
  }
}

}  // namespace tauguard::calibration
