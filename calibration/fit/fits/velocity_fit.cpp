// The velocity-based fit (eq. 4.45, 4.46, 4.21; section 4.5.2). docs/calibration.md
// derives it; velocity_fit.hpp summarises it.
#include "tauguard/calibration/fit/fits/velocity_fit.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "tauguard/calibration/fit/fits/streaming_lsq.hpp"
#include "tauguard/calibration/fit/fits/warning_text.hpp"
#include "tauguard/firmware/detector/lag.hpp"

namespace tauguard::calibration {
namespace {

// The detector's own lag (firmware/detector/lag.hpp) in double, on a scalar: started on the
// first sample (y = 0), then stepped with the detector's weight w. Linear in x, so the lag of
// a table's value is the sum of the table's entries times the lags of the bins' indicators.
struct ScalarLag {
  detector::Lag<detector::DoubleArith> lag;
  bool started = false;
  double step(double w, double x) {
    if (!started) {
      started = true;
      return lag.start(x);
    }
    fx::Status ignore{};  // doubles do not saturate
    return lag.step(w, x, ignore);
  }
};

// Which filled bin stands for each bin: itself if filled, else the nearest filled one
// (a tie goes to the one nearer qd = 0, where the robot spends more time).
std::vector<int> groups_of(const std::vector<int>& filled, int bins) {
  const int centre = bins / 2;
  std::vector<int> group(static_cast<std::size_t>(bins), 0);
  for (int b = 0; b < bins; ++b) {
    int best = 0;
    for (int g = 1; g < static_cast<int>(filled.size()); ++g) {
      const int d = std::abs(filled[static_cast<std::size_t>(g)] - b), db = std::abs(filled[static_cast<std::size_t>(best)] - b);
      if (d < db || (d == db && std::abs(filled[static_cast<std::size_t>(g)] - centre) <
                                    std::abs(filled[static_cast<std::size_t>(best)] - centre))) {
        best = g;
      }
    }
    group[static_cast<std::size_t>(b)] = best;
  }
  return group;
}

// The columns of the least-squares problem(s): [gamma?][tau_fme per group] for r, and
// for r_s the same with its own gamma_s (separate) or the shared gamma and a second block
// of groups (combined).
struct Layout {
  bool gamma = false;  // gamma is an unknown (else it is moved to the right-hand side)
  int groups = 0;
  int motor_table = 0;   // first column of tau_fme
  int sensor_table = 0;  // first column of tau_sfe (in its own problem when separate)
  int unknowns_motor = 0, unknowns_sensor = 0;
};

}  // namespace

VelocityJointFit fit_velocity(const std::vector<Series>& training, int j, const JointCalibration& defaults,
                              const VelocityFitOptions& o, double margin, double min_h_range,
                              std::vector<std::string>& warnings) {
  VelocityJointFit out;
  const std::string name = "joint " + std::to_string(j + 1);
  if (training.empty()) return out;
  const int bins = training.front().velocity_bins;
  for (const Series& s : training) {
    if (s.velocity_bins != bins || s.velocity_bin_width != training.front().velocity_bin_width) {
      throw std::invalid_argument(s.file + ": another velocity bin layout than " + training.front().file);
    }
  }
  if (bins < 1) throw std::invalid_argument("the replay gives no velocity bins");
  const double width = training.front().velocity_bin_width;
  out.has_sensor = std::all_of(training.begin(), training.end(), [](const Series& s) { return s.has_r_s; });
  out.combined = out.has_sensor && o.problem != VelocityProblem::kSeparate;
  if (o.problem == VelocityProblem::kCombined && !out.has_sensor) {
    warnings.push_back(name + ": the combined velocity-based problem (eq. 4.21) needs torque sensors in every log; "
                       "fitting eq. 4.45 alone");
  }

  // Samples per bin decide which bins get their own values.
  out.samples.assign(static_cast<std::size_t>(bins), 0);
  double h_min = INFINITY, h_max = -INFINITY;
  for (const Series& s : training) {
    for (int k = 0; k < s.rows; ++k) {
      ++out.samples[static_cast<std::size_t>(s.bin[static_cast<std::size_t>(k * s.dof + j)])];
      h_min = std::min(h_min, s.at(s.h, k, j));
      h_max = std::max(h_max, s.at(s.h, k, j));
    }
  }
  std::vector<int> filled;
  for (int b = 0; b < bins; ++b) {
    const long n = out.samples[static_cast<std::size_t>(b)];
    if (n >= o.min_bin_samples) filled.push_back(b);
    else if (n > 0) ++out.bins_sparse;
  }
  out.bins_filled = static_cast<int>(filled.size());
  if (filled.empty()) {
    warnings.push_back(name + ": no velocity bin has " + std::to_string(o.min_bin_samples) +
                       " samples: the velocity-based thresholds (eq. 4.45, 4.46) are not fitted");
    return out;
  }
  const int half = bins / 2;
  out.qd_low = (filled.front() - half) * width;
  out.qd_high = (filled.back() - half) * width;
  const int unvisited = bins - out.bins_filled - out.bins_sparse;
  if (out.bins_sparse > 0 || unvisited > 0) {
    warnings.push_back(name + ": velocity tables: " + std::to_string(out.bins_filled) + " of " + std::to_string(bins) +
                       " bins have >= " + std::to_string(o.min_bin_samples) + " samples (qd " + warning_number(out.qd_low) + " to " +
                       warning_number(out.qd_high) + " rad/s); " + std::to_string(out.bins_sparse) + " visited bins with fewer and " +
                       std::to_string(unvisited) + " unvisited ones take the values of the nearest of those");
  }
  const std::vector<int> group = groups_of(filled, bins);

  Layout L;
  L.groups = out.bins_filled;
  L.gamma = h_max - h_min >= min_h_range;
  const double gamma_default = defaults.number(detector::families::Velocity::kName, "gamma").value_or(0);
  const double gamma_s_default = defaults.number(detector::families::VelocitySensor::kName, "gamma").value_or(0);
  if (!L.gamma) {
    warnings.push_back(name + ": h spans only " + warning_number(h_max - h_min) + " N m (< " + warning_number(min_h_range) +
                       "): the velocity-based gamma cannot be identified from these logs; it keeps its default " +
                       warning_number(gamma_default) + (out.has_sensor ? " (gamma_s " + warning_number(gamma_s_default) + ")" : ""));
  }
  L.motor_table = L.gamma ? 1 : 0;
  L.sensor_table = out.combined ? L.motor_table + L.groups : L.motor_table;
  L.unknowns_motor = out.combined ? L.sensor_table + L.groups : L.motor_table + L.groups;
  L.unknowns_sensor = out.combined ? 0 : L.motor_table + L.groups;

  StreamingLeastSquares motor(L.unknowns_motor);
  StreamingLeastSquares sensor(std::max(L.unknowns_sensor, 1));
  std::vector<double> x(static_cast<std::size_t>(L.unknowns_motor), 0.0), lam(static_cast<std::size_t>(L.groups), 0.0);
  for (const Series& s : training) {
    const double w = s.lag_input[static_cast<std::size_t>(j)];
    std::vector<ScalarLag> lags(static_cast<std::size_t>(L.groups));
    for (int k = 0; k < s.rows; ++k) {
      const int g = group[static_cast<std::size_t>(s.bin[static_cast<std::size_t>(k * s.dof + j)])];
      for (int c = 0; c < L.groups; ++c) lam[static_cast<std::size_t>(c)] = lags[static_cast<std::size_t>(c)].step(w, c == g ? 1.0 : 0.0);
      const double h = s.at(s.h, k, j);
      // (4.45): r = gamma h + sum tau_fme Lambda.
      std::fill(x.begin(), x.end(), 0.0);
      if (L.gamma) x[0] = h;
      for (int c = 0; c < L.groups; ++c) x[static_cast<std::size_t>(L.motor_table + c)] = lam[static_cast<std::size_t>(c)];
      motor.add(x.data(), s.at(s.r, k, j) - (L.gamma ? 0 : gamma_default * h));
      if (!out.has_sensor) continue;
      // (4.46) with the sign of eq. 4.31: r_s = gamma_s h - sum tau_sfe Lambda.
      std::fill(x.begin(), x.end(), 0.0);
      if (L.gamma) x[0] = h;
      for (int c = 0; c < L.groups; ++c) x[static_cast<std::size_t>(L.sensor_table + c)] = -lam[static_cast<std::size_t>(c)];
      const double gs = out.combined ? gamma_default : gamma_s_default;
      const double ys = s.at(s.r_s, k, j) - (L.gamma ? 0 : gs * h);
      if (!out.combined) {
        sensor.add(x.data(), ys);
        continue;
      }
      motor.add(x.data(), ys);
      // (4.21): the measured sum of the two model errors in this cycle's bin.
      std::fill(x.begin(), x.end(), 0.0);
      x[static_cast<std::size_t>(L.motor_table + g)] = 1;
      x[static_cast<std::size_t>(L.sensor_table + g)] = 1;
      motor.add(x.data(), s.at(s.sensor_motor_gap, k, j));
    }
  }

  const auto solved = [&](StreamingLeastSquares& ls, const char* what) {
    const StreamingLeastSquares::Solution sol = ls.solve();
    out.unknowns += ls.unknowns();
    out.rank += sol.rank;
    if (sol.rank < ls.unknowns()) {
      warnings.push_back(name + ": the velocity-based least squares on " + what + " has rank " + std::to_string(sol.rank) +
                         " of " + std::to_string(ls.unknowns()) +
                         " unknowns (h and the bins' lags are not independent in these logs): the basic solution is used");
    }
    return sol.theta;
  };
  const Eigen::VectorXd theta = solved(motor, out.combined ? "r and r_s (combined through eq. 4.21)" : "r (eq. 4.45)");
  Eigen::VectorXd theta_s;
  if (out.has_sensor && !out.combined) theta_s = solved(sensor, "r_s (eq. 4.46)");

  // Each family's gamma and per-group table, then L and U as the extreme errors per group.
  const auto finish = [&](VelocityFamilyFit& f, const Eigen::VectorXd& th, int table, double gamma_fixed, bool on_sensor) {
    f.fitted = true;
    f.gamma_fitted = L.gamma;
    f.gamma = L.gamma ? th[0] : gamma_fixed;
    std::vector<double> tau(static_cast<std::size_t>(L.groups));
    for (int c = 0; c < L.groups; ++c) tau[static_cast<std::size_t>(c)] = th[table + c];
    std::vector<double> lo(tau.size(), INFINITY), hi(tau.size(), -INFINITY);
    double sq = 0;
    long n = 0;
    for (const Series& s : training) {
      const double w = s.lag_input[static_cast<std::size_t>(j)];
      ScalarLag lag;  // the lag of tau(bin), as the detector steps it
      for (int k = 0; k < s.rows; ++k) {
        const int g = group[static_cast<std::size_t>(s.bin[static_cast<std::size_t>(k * s.dof + j)])];
        const double shifted = lag.step(w, tau[static_cast<std::size_t>(g)]);
        const double e = on_sensor ? s.at(s.r_s, k, j) - f.gamma * s.at(s.h, k, j) + shifted
                                   : s.at(s.r, k, j) - f.gamma * s.at(s.h, k, j) - shifted;
        lo[static_cast<std::size_t>(g)] = std::min(lo[static_cast<std::size_t>(g)], e);
        hi[static_cast<std::size_t>(g)] = std::max(hi[static_cast<std::size_t>(g)], e);
        sq += e * e;
        ++n;
      }
    }
    f.error_rms = n > 0 ? std::sqrt(sq / static_cast<double>(n)) : 0;
    f.half_min = INFINITY;
    f.half_max = 0;
    for (std::size_t c = 0; c < tau.size(); ++c) {
      // The margin widens each bin's band about its own middle, as it widens the symmetric
      // bands: the training peak sits at 1/(1 + margin) of the half-width.
      const double m = on_sensor && o.sensor_margin ? *o.sensor_margin : margin;
      const double mid = (lo[c] + hi[c]) / 2, halfwidth = (1 + m) * (hi[c] - lo[c]) / 2;
      lo[c] = mid - halfwidth;
      hi[c] = mid + halfwidth;
      f.half_min = std::min(f.half_min, halfwidth);
      f.half_max = std::max(f.half_max, halfwidth);
    }
    f.model_error.resize(static_cast<std::size_t>(bins));
    f.lower.resize(static_cast<std::size_t>(bins));
    f.upper.resize(static_cast<std::size_t>(bins));
    for (int b = 0; b < bins; ++b) {
      const auto g = static_cast<std::size_t>(group[static_cast<std::size_t>(b)]);
      f.model_error[static_cast<std::size_t>(b)] = tau[g];
      f.lower[static_cast<std::size_t>(b)] = lo[g];
      f.upper[static_cast<std::size_t>(b)] = hi[g];
    }
  };
  finish(out.motor, theta, L.motor_table, gamma_default, false);
  if (out.has_sensor) {
    if (out.combined) finish(out.sensor, theta, L.sensor_table, gamma_default, true);
    else finish(out.sensor, theta_s, L.motor_table, gamma_s_default, true);
  }
  out.fitted = true;
  return out;
}

}  // namespace tauguard::calibration
