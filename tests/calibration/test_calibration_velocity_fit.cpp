// The velocity-based fit (eq. 4.45, 4.46, 4.21) on synthetic replays whose answer is known:
// residuals generated with a known gamma and known velocity tables through the detector's
// lag are fitted back exactly (alone, apart and combined); bins with too few samples take
// their nearest filled bin's values with a warning; L and U bound every training error of
// their bin and are tight; the calibration carries the tables and the bin layout.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "tauguard/calibration/fit/fits/decompositions.hpp"
#include "tauguard/calibration/fit/fits/fit.hpp"
#include "tauguard/calibration/fit/fits/streaming_lsq.hpp"
#include "tauguard/calibration/fit/fits/velocity_fit.hpp"

namespace tauguard::calibration {
namespace {

constexpr double kT = 1e-3, kKi = 20, kWidth = 0.06;
constexpr int kBins = 129, kHalf = kBins / 2;

// A friction-like model error: a Coulomb step, viscous slope and a constant bias (the
// shape and bias of the thesis's Fig. 4.4).
double tau_fme(double qd) { return 0.3 + 0.5 * std::tanh(qd / 0.05) + 0.2 * qd; }
double tau_sfe(double qd) { return -0.1 + 0.25 * std::tanh(qd / 0.08) - 0.4 * qd; }
double centre_of(int bin) { return (bin - kHalf) * kWidth; }

struct Truth {
  double gamma = 0.0020, gamma_s = 0.0020;  // Table 4.2, joint 1
  double noise = 0;                         // amplitude of a deterministic disturbance on r, r_s
};

// rows cycles of one joint moving with qd(t) over about +-0.9 rad/s; the residuals are
// gamma h + lag(tau_fme(bin)) (+ noise) and gamma_s h - lag(tau_sfe(bin)) (+ noise), the
// measured sum of eq. 4.21 is tau_fme + tau_sfe in the cycle's bin, lagged as the detector
// lags (y[0] = 0, y[k] = phi y[k-1] + w (x[k] + x[k-1])).
Series synthetic(int rows, const Truth& truth) {
  Series s;
  s.file = "synthetic";
  s.resize(rows, 1);
  s.has_r_s = true;
  s.velocity_bins = kBins;
  s.velocity_bin_width = kWidth;
  const double phi = std::exp(-kKi * kT);
  s.lag_phi = {phi};
  s.lag_input = {(1 - phi) / 2};
  double lag_m = 0, lag_s = 0, prev_m = 0, prev_s = 0;
  for (int k = 0; k < rows; ++k) {
    const double t = k * kT;
    const auto i = static_cast<std::size_t>(k);
    const double qd = 0.6 * std::sin(0.9 * t) + 0.3 * std::sin(2.3 * t + 0.4);
    const int bin = static_cast<int>(std::lround(qd / kWidth)) + kHalf;
    const double xm = tau_fme(centre_of(bin)), xs = tau_sfe(centre_of(bin));
    if (k > 0) {
      lag_m = phi * lag_m + s.lag_input[0] * (xm + prev_m);
      lag_s = phi * lag_s + s.lag_input[0] * (xs + prev_s);
    }
    prev_m = xm;
    prev_s = xs;
    const double h = 20 * std::sin(0.4 * t) + 8 * std::cos(1.7 * t);
    const double d = truth.noise * (std::sin(37 * t) * std::cos(0.3 * t) + 0.4 * std::sin(91 * t + 1));
    s.t[i] = t;
    s.q[i] = 0.5 * std::cos(0.9 * t);
    s.qd[i] = qd;
    s.bin[i] = bin;
    s.h[i] = h;
    s.r[i] = truth.gamma * h + lag_m + d;
    s.r_s[i] = truth.gamma_s * h - lag_s - d;
    s.sensor_motor_gap[i] = xm + xs;
  }
  return s;
}

JointCalibration defaults() {
  JointCalibration d;
  d.set_number("velocity", "gamma", 0.5);
  d.set_number("velocity_sensor", "gamma", 0.7);
  return d;
}

// The error of the fitted family about its centre in every cycle, recomputed from the
// fitted tables here (not by the fit's code).
std::vector<double> errors(const Series& s, const VelocityFamilyFit& f, bool on_sensor) {
  std::vector<double> e(static_cast<std::size_t>(s.rows));
  double lag = 0, prev = 0;
  for (int k = 0; k < s.rows; ++k) {
    const double x = f.model_error[static_cast<std::size_t>(s.bin[static_cast<std::size_t>(k)])];
    if (k > 0) lag = s.lag_phi[0] * lag + s.lag_input[0] * (x + prev);
    prev = x;
    const double c = f.gamma * s.h[static_cast<std::size_t>(k)];
    e[static_cast<std::size_t>(k)] = on_sensor ? s.r_s[static_cast<std::size_t>(k)] - c + lag : s.r[static_cast<std::size_t>(k)] - c - lag;
  }
  return e;
}

// Every visited bin its own unknown (min_bin_samples 1), so that the data are exactly of the
// model's form and least squares must return the truth.
VelocityFitOptions exact(VelocityProblem problem = VelocityProblem::kAuto) {
  VelocityFitOptions o;
  o.min_bin_samples = 1;
  o.problem = problem;
  return o;
}

void expect_tables_recovered(const VelocityJointFit& v, const Truth& truth, bool sensor) {
  ASSERT_TRUE(v.fitted);
  EXPECT_TRUE(v.motor.gamma_fitted);
  EXPECT_NEAR(v.motor.gamma, truth.gamma, 1e-9);
  int checked = 0;
  for (int b = 0; b < kBins; ++b) {
    if (v.samples[static_cast<std::size_t>(b)] == 0) continue;
    EXPECT_NEAR(v.motor.model_error[static_cast<std::size_t>(b)], tau_fme(centre_of(b)), 1e-7) << "bin " << b;
    if (sensor) {
      EXPECT_NEAR(v.sensor.model_error[static_cast<std::size_t>(b)], tau_sfe(centre_of(b)), 1e-7) << "bin " << b;
    }
    ++checked;
  }
  EXPECT_EQ(checked, v.bins_filled);
  EXPECT_GT(checked, 20);  // +-0.9 rad/s in 0.06 rad/s bins
  if (sensor) {
    EXPECT_NEAR(v.sensor.gamma, truth.gamma_s, 1e-9);
  }
}

TEST(VelocityFit, StreamingLeastSquaresMatchesADirectSolve) {
  // More rows than one block, so that the folding of blocks is exercised.
  const int n = 2500, p = 4;
  Eigen::MatrixXd X(n, p);
  Eigen::VectorXd y(n);
  for (int k = 0; k < n; ++k) {
    for (int c = 0; c < p; ++c) X(k, c) = std::sin(0.01 * (c + 1) * k + c) * (c == 0 ? 40 : 1);
    y[k] = std::cos(0.003 * k) + 0.1 * std::sin(0.7 * k);
  }
  StreamingLeastSquares ls(p, 300);
  for (int k = 0; k < n; ++k) {
    const Eigen::RowVectorXd row = X.row(k);
    ls.add(row.data(), y[k]);
  }
  const auto sol = ls.solve();
  const Eigen::VectorXd direct = linalg::pivoted_qr_solve(X, y);
  EXPECT_EQ(sol.rank, p);
  EXPECT_LT((sol.theta - direct).norm(), 1e-10 * direct.norm());
  EXPECT_NEAR(sol.residual_norm, (X * direct - y).norm(), 1e-9);
}

TEST(VelocityFit, RecoversGammaAndTheMotorTableWithoutSensors) {
  const Truth truth;
  Series s = synthetic(15000, truth);
  s.has_r_s = false;
  std::vector<std::string> w;
  const VelocityJointFit v = fit_velocity({s}, 0, defaults(), exact(), 0.1, 0.01, w);
  EXPECT_FALSE(v.has_sensor);
  EXPECT_FALSE(v.sensor.fitted);
  expect_tables_recovered(v, truth, false);
}

TEST(VelocityFit, RecoversBothTablesApartAndCombinedThroughEq421) {
  Truth truth;
  truth.gamma_s = -0.0054;  // apart, gamma_s differs from gamma
  VelocityFitOptions o = exact(VelocityProblem::kSeparate);
  std::vector<std::string> w;
  const VelocityJointFit apart = fit_velocity({synthetic(15000, truth)}, 0, defaults(), o, 0.1, 0.01, w);
  EXPECT_FALSE(apart.combined);
  expect_tables_recovered(apart, truth, true);

  truth.gamma_s = truth.gamma;  // combined: gamma = gamma_s (eq. 4.47)
  o.problem = VelocityProblem::kAuto;
  const VelocityJointFit combined = fit_velocity({synthetic(15000, truth)}, 0, defaults(), o, 0.1, 0.01, w);
  EXPECT_TRUE(combined.combined);
  expect_tables_recovered(combined, truth, true);
  EXPECT_EQ(combined.unknowns, 1 + 2 * combined.bins_filled);
  EXPECT_EQ(combined.rank, combined.unknowns);
}

// sensor_margin widens the family on r_s alone: its half-widths scale by (1 + 1) / (1 + 0.1)
// against the common margin's, the family on r is unchanged.
TEST(VelocityFit, SensorMarginWidensOnlyTheSensorFamily) {
  Truth truth;
  truth.noise = 0.05;
  const Series s = synthetic(12000, truth);
  std::vector<std::string> w;
  const VelocityJointFit common = fit_velocity({s}, 0, defaults(), {}, 0.1, 0.01, w);
  VelocityFitOptions o;
  o.sensor_margin = 1.0;
  const VelocityJointFit apart = fit_velocity({s}, 0, defaults(), o, 0.1, 0.01, w);
  ASSERT_TRUE(common.fitted && apart.fitted);
  EXPECT_DOUBLE_EQ(apart.motor.half_max, common.motor.half_max);
  EXPECT_NEAR(apart.sensor.half_max, common.sensor.half_max * 2.0 / 1.1, 1e-9);
  EXPECT_NEAR(apart.sensor.half_min, common.sensor.half_min * 2.0 / 1.1, 1e-9);
}

TEST(VelocityFit, LowerAndUpperBoundEveryTrainingErrorOfTheirBinAndAreTight) {
  Truth truth;
  truth.noise = 0.05;
  const Series s = synthetic(12000, truth);
  const double margin = 0.1;
  std::vector<std::string> w;
  const VelocityJointFit v = fit_velocity({s}, 0, defaults(), {}, margin, 0.01, w);
  ASSERT_TRUE(v.fitted);
  for (const bool on_sensor : {false, true}) {
    const VelocityFamilyFit& f = on_sensor ? v.sensor : v.motor;
    const std::vector<double> e = errors(s, f, on_sensor);
    // Peak per band (a filled bin and the sparse bins merged into it share one).
    std::map<std::pair<double, double>, double> peak;
    for (int k = 0; k < s.rows; ++k) {
      const int b = s.bin[static_cast<std::size_t>(k)];
      const double lo = f.lower[static_cast<std::size_t>(b)], hi = f.upper[static_cast<std::size_t>(b)];
      const double x = e[static_cast<std::size_t>(k)];
      ASSERT_LE(lo, x) << "cycle " << k << " bin " << b;
      ASSERT_LE(x, hi) << "cycle " << k << " bin " << b;
      double& p = peak[{lo, hi}];
      p = std::max(p, std::fabs(x - (lo + hi) / 2) / ((hi - lo) / 2));
    }
    // In every band the extreme error sits at 1/(1 + margin) of the half-width: L and U are
    // the extremes, widened by the margin, not looser.
    EXPECT_EQ(static_cast<int>(peak.size()), v.bins_filled);
    for (const auto& [band, p] : peak) EXPECT_NEAR(p, 1 / (1 + margin), 1e-9) << band.first << " " << band.second;
  }
}

TEST(VelocityFit, SparseBinsTakeTheirNearestFilledBinsValuesWithAWarning) {
  const Series s = synthetic(20000, Truth{});
  VelocityFitOptions o;
  o.min_bin_samples = 400;  // leaves the slow passes through the outer bins short
  std::vector<std::string> w;
  const VelocityJointFit v = fit_velocity({s}, 0, defaults(), o, 0.1, 0.01, w);
  ASSERT_TRUE(v.fitted);
  ASSERT_GT(v.bins_sparse, 0);
  std::vector<int> filled;
  for (int b = 0; b < kBins; ++b) {
    if (v.samples[static_cast<std::size_t>(b)] >= 400) filled.push_back(b);
  }
  ASSERT_EQ(static_cast<int>(filled.size()), v.bins_filled);
  for (int b = 0; b < kBins; ++b) {
    if (v.samples[static_cast<std::size_t>(b)] >= 400) continue;
    int nearest = filled.front();
    for (int g : filled) {
      if (std::abs(g - b) < std::abs(nearest - b) || (std::abs(g - b) == std::abs(nearest - b) && std::abs(g - kHalf) < std::abs(nearest - kHalf))) {
        nearest = g;
      }
    }
    for (const VelocityFamilyFit* f : {&v.motor, &v.sensor}) {
      EXPECT_EQ(f->model_error[static_cast<std::size_t>(b)], f->model_error[static_cast<std::size_t>(nearest)]) << b;
      EXPECT_EQ(f->lower[static_cast<std::size_t>(b)], f->lower[static_cast<std::size_t>(nearest)]) << b;
      EXPECT_EQ(f->upper[static_cast<std::size_t>(b)], f->upper[static_cast<std::size_t>(nearest)]) << b;
    }
  }
  // Unvisited bins beyond the range take the end bins' values, as the detector would.
  EXPECT_EQ(v.motor.model_error[0], v.motor.model_error[static_cast<std::size_t>(filled.front())]);
  EXPECT_EQ(v.motor.upper[kBins - 1], v.motor.upper[static_cast<std::size_t>(filled.back())]);
  // The sparse bins' samples are still inside the bands they were given.
  const std::vector<double> e = errors(s, v.motor, false);
  for (int k = 0; k < s.rows; ++k) {
    const auto b = static_cast<std::size_t>(s.bin[static_cast<std::size_t>(k)]);
    ASSERT_LE(v.motor.lower[b], e[static_cast<std::size_t>(k)]);
    ASSERT_LE(e[static_cast<std::size_t>(k)], v.motor.upper[b]);
  }
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("joint 1: velocity tables: " + std::to_string(v.bins_filled) + " of 129 bins have >= 400 samples"),
            std::string::npos) << w[0];
  EXPECT_NE(w[0].find(std::to_string(v.bins_sparse) + " visited bins with fewer"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("take the values of the nearest"), std::string::npos) << w[0];
}

TEST(VelocityFit, NoFilledBinMeansNotFittedWithAWarning) {
  VelocityFitOptions o;
  o.min_bin_samples = 100000;
  std::vector<std::string> w;
  const VelocityJointFit v = fit_velocity({synthetic(3000, Truth{})}, 0, defaults(), o, 0.1, 0.01, w);
  EXPECT_FALSE(v.fitted);
  EXPECT_FALSE(v.motor.fitted);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("no velocity bin has 100000 samples"), std::string::npos) << w[0];
}

TEST(VelocityFit, GammaKeepsItsDefaultWhenHDoesNotVary) {
  Series s = synthetic(12000, Truth{});
  for (int k = 0; k < s.rows; ++k) {
    const auto i = static_cast<std::size_t>(k);
    s.r[i] -= 0.0020 * s.h[i] - 0.5 * 1.5;  // as if h were 1.5 throughout, with the default gamma 0.5
    s.r_s[i] -= 0.0020 * s.h[i] - 0.5 * 1.5;
    s.h[i] = 1.5;
  }
  std::vector<std::string> w;
  const VelocityJointFit v = fit_velocity({s}, 0, defaults(), exact(), 0.1, 0.01, w);
  ASSERT_TRUE(v.fitted);
  EXPECT_FALSE(v.motor.gamma_fitted);
  EXPECT_EQ(v.motor.gamma, 0.5);
  ASSERT_EQ(w.size(), 2u);  // the tables' unvisited bins, and gamma
  EXPECT_NE(w[1].find("joint 1: h spans only 0 N m"), std::string::npos) << w[1];
  EXPECT_NE(w[1].find("the velocity-based gamma cannot be identified"), std::string::npos) << w[1];
  EXPECT_NE(w[1].find("keeps its default 0.5"), std::string::npos) << w[1];
  const int b = s.bin[5000];
  EXPECT_NEAR(v.motor.model_error[static_cast<std::size_t>(b)], tau_fme(centre_of(b)), 1e-7);
}

TEST(VelocityFit, TheCalibrationCarriesTablesGammaAndLayout) {
  RobotDefaults d;
  d.robot = "synthetic";
  d.dof = 1;
  d.observer_gain = {kKi};
  d.joints = {defaults()};
  FitOptions o;
  const FitResult f = fit({synthetic(10000, Truth{})}, d, o);
  const Calibration c = make_calibration(f, d, kT, {kKi}, o.margin);
  ASSERT_TRUE(c.velocity_bins.has_value());
  EXPECT_EQ(c.velocity_bins->count, kBins);
  EXPECT_EQ(c.velocity_bins->width, kWidth);
  ASSERT_NE(c.joints[0].table("velocity"), nullptr);
  ASSERT_NE(c.joints[0].table("velocity_sensor"), nullptr);
  EXPECT_EQ(*c.joints[0].number("velocity", "gamma"), f.joints[0].velocity.motor.gamma);
  EXPECT_EQ(c.joints[0].table("velocity")->model_error, f.joints[0].velocity.motor.model_error);
  EXPECT_EQ(c.joints[0].table("velocity_sensor")->upper, f.joints[0].velocity.sensor.upper);
  EXPECT_EQ(c.joints[0].table("velocity")->model_error.size(), static_cast<std::size_t>(kBins));
}

}  // namespace
}  // namespace tauguard::calibration
