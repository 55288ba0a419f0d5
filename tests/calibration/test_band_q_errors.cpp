// B_Q of a constant-velocity trajectory: after the start-up transient the estimate is exact
// but for noise, so the acceleration and product errors vanish without noise, and with
// noise the acceleration error is the noise's alone (the estimator is linear: the same
// noise on a resting arm gives the same q^dd error). Also Q's pair order, the noise model
// and the rounding of written bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tauguard/calibration/band/band_file.hpp"
#include "tauguard/calibration/band/filter_catalogue.hpp"
#include "tauguard/calibration/band/position_noise.hpp"
#include "tauguard/calibration/band/q_error_run.hpp"
#include "tauguard/calibration/band/startup_transient.hpp"
#include "band_test_trajectories.hpp"

namespace band = tauguard::calibration::band;

namespace {

band::RunSettings settings() {
  band::RunSettings s;
  s.filter = band::filter_named("butterworth5_20hz_1khz").design;
  s.sample_time = 1e-3;
  return s;
}

TEST(BandConstantVelocity, NoErrorAfterTheTransientWithoutNoise) {
  band::testing::ConstantVelocityTrajectory tr({0.0, 0.5, -0.3}, {0.8, -0.4, 0.0}, 1.5);
  const band::RunResult r = band::measure_q_errors(tr, settings());
  ASSERT_FALSE(r.starts_at_rest);
  // 1e-6 of the start-up peak (~30 rad/s^2 per rad/s) remains at most.
  for (const auto& m : r.bounds.qdd) EXPECT_LT(m.value, 5e-5);
  for (const auto& m : r.bounds.qd) EXPECT_LT(m.value, 1e-6);
  for (const auto& m : r.bounds.qd_products) EXPECT_LT(m.value, 1e-6);
  for (const auto& m : r.bounds.qd_squares) EXPECT_LT(m.value, 1e-6);
}

TEST(BandConstantVelocity, WithNoiseTheAccelerationErrorIsTheNoisesAlone) {
  band::RunSettings s = settings();
  s.noise = {0, 2e-6, 7};
  s.skip_s = 1.0;  // the same window for both runs, well after the transient
  band::testing::ConstantVelocityTrajectory moving({0.0, 0.5}, {0.8, -0.4}, 2.0);
  band::testing::ConstantVelocityTrajectory resting({0.0, 0.5}, {0.0, 0.0}, 2.0);
  const band::RunResult a = band::measure_q_errors(moving, s);
  const band::RunResult b = band::measure_q_errors(resting, s);
  for (int j = 0; j < 2; ++j) {
    const auto u = static_cast<std::size_t>(j);
    ASSERT_GT(b.bounds.qdd[u].value, 1e-3) << "the noise must show";  // ~3600 rad/s^2 per rad of sigma
    EXPECT_NEAR(a.bounds.qdd[u].value, b.bounds.qdd[u].value, 1e-9 * b.bounds.qdd[u].value + 1e-7);
    EXPECT_NEAR(a.bounds.qd[u].value, b.bounds.qd[u].value, 1e-9 * b.bounds.qd[u].value + 1e-9);
  }
  // The products are not linear in the error: moving, they carry qd_i qd~_j terms the resting arm lacks.
  EXPECT_GT(a.bounds.qd_products[0].value, 10 * b.bounds.qd_products[0].value);
}

TEST(BandQ, PairOrderIsQsOrder) {
  int k = 0;
  for (int i = 0; i < 7; ++i) {
    for (int j = i + 1; j < 7; ++j) EXPECT_EQ(band::pair_index(i, j, 7), k++);
  }
  EXPECT_EQ(k, 21);
}

TEST(BandNoise, SeededQuantisedAndChecked) {
  band::PositionNoise a({0, 1e-3, 42}), b({0, 1e-3, 42}), c({0, 1e-3, 43});
  double sum = 0, sum2 = 0, diff = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = a.measure(0.0);
    EXPECT_EQ(x, b.measure(0.0));
    diff += std::abs(x - c.measure(0.0));
    sum += x;
    sum2 += x * x;
  }
  EXPECT_GT(diff, 0.0);
  EXPECT_NEAR(sum / n, 0.0, 4 * 1e-3 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 1e-3, 0.03e-3);
  band::PositionNoise q({1024, 0, 1});
  const double step = 2 * std::numbers::pi / 1024;
  EXPECT_DOUBLE_EQ(q.measure(0.4 * step), 0.0);
  EXPECT_DOUBLE_EQ(q.measure(2.6 * step), 3 * step);
  EXPECT_THROW(band::check_noise_model({0, -1e-5, 1}), std::invalid_argument);
  EXPECT_THROW(band::check_noise_model({-4, 0, 1}), std::invalid_argument);
}

TEST(BandFile, BoundsAreRoundedUp) {
  for (double v : {0.377251234, 4.8180001e-5, 1.0, 0.999999999, 123456.71}) {
    EXPECT_GE(std::strtod(band::bound_text(v).c_str(), nullptr), v) << v;
    EXPECT_LE(std::strtod(band::bound_text(v).c_str(), nullptr), v * (1 + 2e-5)) << v;
  }
  EXPECT_EQ(band::bound_text(0.0), "0");
}

}  // namespace
