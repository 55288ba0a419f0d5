// The data preparation: zero-phase filtering, central differences, logs to samples with
// the clipping, NaN and missing-sensor diagnoses, and the whole chain from a simulated
// 1 kHz log (torques from the true model and friction, with noise) to the estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tauguard/identification/data/differentiation.hpp"
#include "tauguard/identification/data/log_samples.hpp"
#include "tauguard/identification/data/zero_phase_filter.hpp"
#include "tauguard/identification/estimation/least_squares_fit.hpp"
#include "tauguard/identification/regression/accumulate_samples.hpp"
#include "tauguard/identification/regression/column_layout.hpp"

namespace tauguard::identification {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(IdentificationData, ZeroPhaseFilterHasNoDelayAndTheSquaredGain) {
  const double rate = 1000, f = 2.0;
  std::vector<double> x(4000), hf(4000);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double t = static_cast<double>(k) / rate;
    x[k] = std::sin(2 * kPi * f * t) + 0.5;
    hf[k] = std::sin(2 * kPi * 200.0 * t);
  }
  const LowPass lp{4, 10.0, rate};
  const auto y = zero_phase_filter(x, lp);
  // A 4th-order Butterworth at f/fc = 0.2: |H|^2 = 1 / (1 + 0.2^8), no phase: y = x to ~3e-6
  // away from the ends (the reflection keeps the ends close too).
  double worst = 0;
  for (std::size_t k = 500; k < 3500; ++k) worst = std::max(worst, std::abs(y[k] - x[k]));
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(std::abs(y.front() - x.front()), 2e-2);
  // 200 Hz is 20 times the cut-off: attenuated by more than 10^5 (|H|^2 of the bilinear
  // design is far smaller still; what is left is the ends' transients).
  const auto z = zero_phase_filter(hf, lp);
  double peak = 0;
  for (std::size_t k = 500; k < 3500; ++k) peak = std::max(peak, std::abs(z[k]));
  EXPECT_LT(peak, 1e-5);
  EXPECT_THROW(zero_phase_filter(x, LowPass{4, 600.0, rate}), std::invalid_argument);
}

TEST(IdentificationData, CentralDifferencesAreSecondOrderAccurate) {
  const double T = 1e-3;
  std::vector<double> q(1000);
  for (std::size_t k = 0; k < q.size(); ++k) q[k] = std::sin(3.0 * static_cast<double>(k) * T);
  const Derivatives d = central_differences(q, T);
  ASSERT_EQ(d.qd.size(), q.size() - 2);
  for (std::size_t k = 1; k + 1 < q.size(); ++k) {
    const double t = static_cast<double>(k) * T;
    // Truncation errors: qd 9 T^2 / 6 * 3, qdd 81 T^2 / 12 * 9.
    EXPECT_NEAR(d.qd[k - 1], 3.0 * std::cos(3.0 * t), 5e-6);
    EXPECT_NEAR(d.qdd[k - 1], -9.0 * std::sin(3.0 * t), 1e-4);
  }
}

// A 1 kHz log of the PUMA following sums of sines, torques from the true model, friction
// and noise.
calibration::Log simulated_log(const RobotModel& robot, double seconds, double noise, unsigned seed,
                               bool friction = true) {
  calibration::Log log;
  log.file = "simulated.csv";
  log.header.robot = robot.name;
  log.header.control_period_s = 1e-3;
  log.header.dof = robot.dof;
  log.header.has_tau_s = true;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, noise);
  std::uniform_real_distribution<double> u(0.0, 2 * kPi);
  const int n = robot.dof;
  std::vector<double> phase(static_cast<std::size_t>(3 * n));
  for (auto& p : phase) p = u(rng);
  std::vector<double> q(n), qd(n), qdd(n), tau(n);
  const int rows = static_cast<int>(seconds * 1000);
  for (int k = 0; k < rows; ++k) {
    const double t = k * 1e-3;
    for (int j = 0; j < n; ++j) {
      q[j] = qd[j] = qdd[j] = 0;
      const double mid = 0.5 * (robot.position_min[j] + robot.position_max[j]);
      const double amp = 0.12 * (robot.position_max[j] - robot.position_min[j]);
      q[j] = mid;
      for (int h = 0; h < 3; ++h) {
        const double w = 2 * kPi * (0.1 + 0.13 * h + 0.03 * j);
        const double ph = phase[static_cast<std::size_t>(3 * j + h)];
        q[j] += amp / (h + 1) * std::sin(w * t + ph);
        qd[j] += amp / (h + 1) * w * std::cos(w * t + ph);
        qdd[j] -= amp / (h + 1) * w * w * std::sin(w * t + ph);
      }
    }
    robot.inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    log.t.push_back(t);
    for (int j = 0; j < n; ++j) {
      const double fr = !friction ? 0.0
                        : (qd[j] > 0 ? robot.coulomb_positive[j] : robot.coulomb_negative[j]) + robot.viscous[j] * qd[j];
      log.q.push_back(q[j]);
      log.tau_m.push_back(tau[j] + fr);
      log.tau_s.push_back(tau[j] + fr + g(rng));
    }
  }
  return log;
}

TEST(IdentificationData, SimulatedLogGivesTheTrueTorqueModel) {
  const RobotModel& robot = robot_model("puma560");
  const calibration::Log log = simulated_log(robot, 40.0, 0.2, 1);
  SamplePreparation prep;
  prep.cutoff_hz = 15;
  prep.downsample = 5;
  const Samples s = prepare_samples(log, robot, prep);
  ASSERT_GT(s.count(), 7000);
  // Filtered and differentiated states close to the analytic ones at that time.
  const int k = s.count() / 2;
  const int row = static_cast<int>(std::lround(s.t[k] / 1e-3));
  EXPECT_NEAR(s.q[k * 6 + 1], log.q[row * 6 + 1], 1e-6);
  const ColumnLayout layout = make_layout(robot, {});
  RegressionAccumulator acc(layout.columns(), robot.dof);
  accumulate_samples(robot, layout, s, acc);
  const LeastSquaresFit fit = fit_least_squares(acc, layout.names);
  // The estimate predicts the noise-free torques of the log to well under the noise.
  const std::vector<double> theta = shipped_parameters(robot, layout);
  double sq = 0;
  std::vector<double> rows(static_cast<std::size_t>(6 * layout.columns()));
  for (int i = 0; i < s.count(); i += 7) {
    regressor_rows(robot, layout, &s.q[i * 6], &s.qd[i * 6], &s.qdd[i * 6], rows.data());
    for (int j = 0; j < 6; ++j) {
      double a = 0, b = 0;
      for (int c = 0; c < layout.columns(); ++c) {
        a += rows[j * layout.columns() + c] * fit.estimate[c];
        b += rows[j * layout.columns() + c] * theta[c];
      }
      sq = std::max(sq, std::abs(a - b));
    }
  }
  EXPECT_LT(sq, 0.1);
  // Friction of the big joints to a few percent.
  EXPECT_NEAR(fit.estimate[layout.coulomb_positive_column(0)], robot.coulomb_positive[0], 0.02 * robot.coulomb_positive[0]);
  EXPECT_NEAR(fit.estimate[layout.viscous_column(1)], robot.viscous[1], 0.02 * robot.viscous[1]);
}

// The log's tau_s replaced by the torque a flexible joint's sensor reads (eq. 2.1): the
// spring's tau_J, where the link is driven by tau_L = tau_J + D K^-1 d/dt tau_J (eq. 2.1c)
// and tau_L is the log's noise-free tau_m. Solved exactly for tau_L linear within each
// millisecond, with D_j / K_j = c[j], and 0.02 N m of noise added.
void make_flexible_sensor(calibration::Log& log, const std::vector<double>& c, unsigned seed) {
  const int n = log.header.dof;
  const double T = log.header.control_period_s;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<double> tau_J(log.tau_m.begin(), log.tau_m.begin() + n);  // starts in equilibrium
  for (std::size_t k = 0; k < log.t.size(); ++k) {
    for (int j = 0; j < n; ++j) {
      const std::size_t at = k * static_cast<std::size_t>(n) + static_cast<std::size_t>(j);
      if (k > 0) {
        const double cj = c[static_cast<std::size_t>(j)], l0 = log.tau_m[at - static_cast<std::size_t>(n)],
                     l1 = log.tau_m[at], slope = (l1 - l0) / T;
        double& x = tau_J[static_cast<std::size_t>(j)];
        x = l1 - cj * slope + (x - l0 + cj * slope) * std::exp(-T / cj);
      }
      log.tau_s[at] = tau_J[static_cast<std::size_t>(j)] + noise(rng);
    }
  }
}

// Eq. 2.12's elasticity columns recover D_j / K_j (2 to 8 ms here) from such data, and the
// fit without them explains the torque far worse. Without friction in the data: to 2 % on
// the arm (joints 1-3, tens of newton metres) and 12 % on the wrist (tenths). With the
// PUMA's Coulomb friction, whose steps at velocity reversals the zero-phase filter spreads
// into d/dt tau over about 3 / cut-off on either side: to 5 % on the arm once the rows
// below 0.3 rad/s are left out (tauguard-identify --min-speed 0.3).
TEST(IdentificationData, ElasticityColumnsRecoverDampingOverStiffness) {
  const RobotModel& robot = robot_model("puma560");
  const int n = robot.dof;
  std::vector<double> c(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) c[static_cast<std::size_t>(j)] = 0.002 + 0.0012 * j;
  SamplePreparation prep;
  prep.cutoff_hz = 15;
  prep.downsample = 5;
  auto fit = [&](const Samples& s, const FrictionColumns& friction, bool elasticity, double min_speed) {
    const ColumnLayout layout = make_layout(robot, friction, elasticity);
    RegressionAccumulator acc(layout.columns(), robot.dof);
    RowSelection rows;
    rows.min_speed = min_speed;
    accumulate_samples(robot, layout, s, acc, rows);
    return std::make_pair(layout, fit_least_squares(acc, layout.names));
  };

  calibration::Log clean = simulated_log(robot, 40.0, 0.0, 3, false);
  make_flexible_sensor(clean, c, 5);
  const Samples s = prepare_samples(clean, robot, prep);
  ASSERT_EQ(s.tau_dot.size(), s.tau.size());
  const FrictionColumns none{false, false, 1e-3};
  const auto [layout, with] = fit(s, none, true, 0.1);
  ASSERT_EQ(layout.names.back(), "DK6");
  EXPECT_EQ(layout.friction_joint(layout.elasticity_column(4)), 4);
  for (int j = 0; j < n; ++j) {
    const double cj = c[static_cast<std::size_t>(j)];
    EXPECT_NEAR(with.estimate[layout.elasticity_column(j)], cj, (j < 3 ? 0.02 : 0.12) * cj) << "joint " << j + 1;
  }
  const auto [rigid_layout, rigid] = fit(s, none, false, 0.1);
  EXPECT_LT(with.residual_sum_of_squares, 0.05 * rigid.residual_sum_of_squares);  // 0.50 against 99 when written

  calibration::Log rough = simulated_log(robot, 40.0, 0.0, 3, true);
  make_flexible_sensor(rough, c, 5);
  const Samples r = prepare_samples(rough, robot, prep);
  const auto [friction_layout, friction_fit] = fit(r, FrictionColumns{}, true, 0.3);
  for (int j = 0; j < 3; ++j) {
    const double cj = c[static_cast<std::size_t>(j)];
    EXPECT_NEAR(friction_fit.estimate[friction_layout.elasticity_column(j)], cj, 0.05 * cj) << "joint " << j + 1;
  }

  // The columns need the torque's derivative: samples without it are refused by name.
  Samples bare = s;
  bare.tau_dot.clear();
  RegressionAccumulator acc(layout.columns(), robot.dof);
  try {
    accumulate_samples(robot, layout, bare, acc);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("simulated.csv: the elasticity columns need d/dt tau"), std::string::npos)
        << e.what();
  }
}

TEST(IdentificationData, ClippedTorquesMissingSensorsAndNaNAreNamed) {
  const RobotModel& robot = robot_model("puma560");
  calibration::Log log = simulated_log(robot, 2.0, 0.0, 2);
  log.tau_s[static_cast<std::size_t>(700 * 6 + 2)] = robot.torque_limit[2];
  try {
    prepare_samples(log, robot, {});
    FAIL();
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("simulated.csv:row 701: column tau_s3: value 89.4"), std::string::npos) << m;
  }
  SamplePreparation commanded;
  commanded.torque = TorqueSource::commanded;
  EXPECT_NO_THROW(prepare_samples(log, robot, commanded));
  log.header.has_tau_s = false;
  try {
    prepare_samples(log, robot, {});
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("no tau_s columns"), std::string::npos) << e.what();
  }
  Samples s = prepare_samples(log, robot, commanded);
  s.qd[static_cast<std::size_t>(10 * 6 + 1)] = std::nan("");
  const ColumnLayout layout = make_layout(robot, {});
  RegressionAccumulator acc(layout.columns(), robot.dof);
  try {
    accumulate_samples(robot, layout, s, acc);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 10"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("qd2 = nan"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tauguard::identification
