// The fixed-point detector against its double-precision twin over a long run with
// differentiated encoder angles, the thesis's Butterworth filters, noisy torques, every
// family enabled and collisions: both must make the same decisions, except where a residual
// is within the documented error band (docs/detector.md, "Fixed point against the twin") of
// a band edge.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "tauguard/firmware/detector/detector.hpp"
#include "lwr4/lwr4_detector.hpp"
#include "tauguard/firmware/generated/filters/butterworth5_20hz_1khz.hpp"
#include "support/detector_harness.hpp"
#include "support/robots.hpp"

namespace tauguard::detector {
namespace {

constexpr int kN = 7;
constexpr double kT = 1e-3;
constexpr int kCycles = 10000;
// The documented error band: the largest difference between a fixed-point residual or
// band edge and the twin's that docs/detector.md allows for this configuration.
constexpr double kErrorBand = 2e-3;  // N m

std::unique_ptr<Parameters<kN>> twin_parameters() {
  auto p = test::base_parameters_for<kN>(test::shipped_robot("lwr4"), kT, 20.0);
  p->use_module_velocity = false;
  p->use_module_acceleration = false;
  p->velocity_filter = generated::filters::kButterworth5_20Hz1Khz;
  p->acceleration_filter = generated::filters::kButterworth5_20Hz1Khz;
  p->has_torque_sensors = true;
  for (int j = 0; j < kN; ++j) {
    p->acceleration_max[j] = 10.0;
    p->motor_friction[j] = {.kind = FrictionKind::kCoulombViscous, .coulomb_plus = 0.3, .coulomb_minus = -0.32,
                            .viscous = 0.1, .deadband = 0.01};
    p->link_friction[j] = {.kind = FrictionKind::kLuGre, .sigma0 = 2000, .sigma1 = 5, .sigma2 = 0.05, .fc = 0.4,
                           .fs = 0.5, .alpha = 20};
    for (int f = 0; f < kNumFamilies; ++f) p->enabled[f][j] = true;
    p->constant_beta[j] = 1.0;
    p->constant_sensor_beta[j] = 1.0;
    p->model_band_constant[j] = 0.6;
    p->velocity_gamma[j] = 0.002;
    p->velocity_sensor_gamma[j] = 0.002;
    for (int b = 0; b < kMaxVelocityBins; ++b) {
      p->velocity_table[j].model_error[b] = 0.05 * std::sin(0.1 * b);
      p->velocity_table[j].lower[b] = -0.9;
      p->velocity_table[j].upper[b] = 0.9;
      p->velocity_sensor_table[j].model_error[b] = -0.04 * std::cos(0.1 * b);
      p->velocity_sensor_table[j].lower[b] = -0.9;
      p->velocity_sensor_table[j].upper[b] = 0.9;
    }
    p->tv_alpha[j] = 0.9;
    p->tv_gamma[j] = 0.01;
    p->tv_eps_fr[j] = 0.2;
    p->tv_lwr_variant[j] = j >= 4;
    p->tv_lwr_c[j] = 0.1;
  }
  return p;
}

TEST(DetectorTwin, FixedAndDoubleMakeTheSameDecisions) {
  auto p = twin_parameters();
  auto cfg_fx = std::make_unique<Config<FixedArith, kN>>(quantize<FixedArith>(*p));
  auto cfg_d = std::make_unique<Config<DoubleArith, kN>>(quantize<DoubleArith>(*p));
  auto fx_det = std::make_unique<Detector<FixedArith, models::lwr4::Model<FixedArith>>>(*cfg_fx);
  auto d_det = std::make_unique<Detector<DoubleArith, models::lwr4::Model<DoubleArith>>>(*cfg_d);

  test::SineTrajectory tr;
  for (int j = 0; j < kN; ++j) {
    tr.c[j] = 0.15 * j - 0.4;
    tr.a[j] = 0.4;
    tr.w[j] = 0.9 + 0.23 * j;
    tr.ph[j] = M_PI / 2;  // at rest at t = 0, where the filters start
  }
  std::mt19937 rng(2026);
  std::normal_distribution<double> noise(0.0, 0.02);
  double worst_residual = 0, worst_edge = 0, worst_family_edge[kNumFamilies] = {}, worst_family_res[kNumFamilies] = {};
  double worst_qd = 0, worst_qdd = 0;
  // Cycles left in each joint's exemption window: the twins' velocity estimates differ by
  // microradians per second, so where they lie on both sides of a friction switch point
  // (0, +-deadband) or of a velocity-table bin edge, the two evaluate the discontinuous
  // friction or table term one cycle apart. The lags carry that difference for a few
  // 1/K_I; docs/detector.md states this clause of the error band.
  int exempt[kN] = {};
  const int kExemptCycles = static_cast<int>(5.0 / 20.0 / kT);
  int exempt_decisions = 0;
  int decisions = 0, mismatches_outside_band = 0, near_edge = 0;
  bool any_collision = false;
  for (int k = 0; k < kCycles; ++k) {
    const double t = k * kT;
    double q[kN], qd[kN], qdd[kN], tau[kN];
    tr.state(t, q, qd, qdd);
    generated::lwr4::inverse_dynamics(q, qd, qdd, tau);
    // Collisions: 200 ms pushes of 3 N m on joint 2 and 1.5 N m on joint 4, every 2 s.
    const bool push = std::fmod(t, 2.0) > 1.0 && std::fmod(t, 2.0) < 1.2;
    Input<FixedArith, kN> in_fx;
    Input<DoubleArith, kN> in_d;
    in_fx.sequence = in_d.sequence = static_cast<std::uint32_t>(k);
    for (int j = 0; j < kN; ++j) {
      const double tau_c = push ? (j == 1 ? 3.0 : (j == 3 ? 1.5 : 0.0)) : 0.0;
      const double sign = qd[j] > 0.01 ? 1 : (qd[j] < -0.01 ? -1 : 0);
      const double tm = tau[j] + 0.31 * sign + 0.1 * qd[j] - tau_c + noise(rng);
      const double ts = tau[j] + 0.4 * sign - tau_c + noise(rng);
      in_fx.q[j] = FixedArith::angle(q[j]);  // both read the same Q28 encoder and Q20 torques
      in_fx.tau_m[j] = FixedArith::signal(tm);
      in_fx.tau_s[j] = FixedArith::signal(ts);
      in_d.q[j] = std::ldexp(in_fx.q[j], -28);
      in_d.tau_m[j] = test::to_double<FixedArith>(in_fx.tau_m[j]);
      in_d.tau_s[j] = test::to_double<FixedArith>(in_fx.tau_s[j]);
    }
    const auto& of = fx_det->step(in_fx);
    const auto& od = d_det->step(in_d);
    ASSERT_EQ(of.faults, 0u) << "cycle " << k;
    ASSERT_EQ(od.faults, 0u) << "cycle " << k;
    any_collision |= od.collision_now;
    for (int j = 0; j < kN; ++j) {
      const double vf = test::to_double<FixedArith>(of.qd[j]), vd = od.qd[j];
      const auto side = [](double v, double at) { return (v > at) - (v < at); };
      const double db = p->motor_friction[j].deadband;
      const auto bin = [&](double v) { return std::lround(std::floor(v / p->velocity_bin_width + 0.5)); };
      const bool straddle = side(vf, 0) != side(vd, 0) || side(vf, db) != side(vd, db) ||
                            side(vf, -db) != side(vd, -db) || bin(vf) != bin(vd);
      if (straddle) exempt[j] = kExemptCycles;
      else if (exempt[j] > 0) --exempt[j];
      worst_qd = std::max(worst_qd, std::abs(test::to_double<FixedArith>(of.qd[j]) - od.qd[j]));
      worst_qdd = std::max(worst_qdd, std::abs(test::to_double<FixedArith>(of.qdd[j]) - od.qdd[j]));
    }
    for (int j = 0; j < kN; ++j) {
      const double res_fx[kNumFamilies] = {
          test::to_double<FixedArith>(of.r[j]),     test::to_double<FixedArith>(of.r_s[j]),
          test::to_double<FixedArith>(of.tau_c[j]), test::to_double<FixedArith>(of.r[j]),
          test::to_double<FixedArith>(of.r_s[j]),   test::to_double<FixedArith>(of.r[j])};
      const double res_d[kNumFamilies] = {od.r[j], od.r_s[j], od.tau_c[j], od.r[j], od.r_s[j], od.r[j]};
      if (exempt[j] > 0) {
        exempt_decisions += kNumFamilies;
        continue;
      }
      for (int f = 0; f < kNumFamilies; ++f) {
        const double lo_fx = test::to_double<FixedArith>(of.lower[f][j]);
        const double hi_fx = test::to_double<FixedArith>(of.upper[f][j]);
        worst_residual = std::max(worst_residual, std::abs(res_fx[f] - res_d[f]));
        worst_edge = std::max({worst_edge, std::abs(lo_fx - od.lower[f][j]), std::abs(hi_fx - od.upper[f][j])});
        worst_family_edge[f] = std::max({worst_family_edge[f], std::abs(lo_fx - od.lower[f][j]), std::abs(hi_fx - od.upper[f][j])});
        worst_family_res[f] = std::max(worst_family_res[f], std::abs(res_fx[f] - res_d[f]));
        const bool c_fx = (of.crossed[j] >> f) & 1, c_d = (od.crossed[j] >> f) & 1;
        ++decisions;
        const double distance = std::min(std::abs(res_d[f] - od.lower[f][j]), std::abs(res_d[f] - od.upper[f][j]));
        if (distance < 2 * kErrorBand) ++near_edge;
        if (c_fx != c_d && distance >= 2 * kErrorBand) ++mismatches_outside_band;
      }
    }
  }
  std::printf("twin: %d decisions compared, %d within 2x the error band of an edge, %d exempt (velocity at a "
              "switch point); largest |fixed - double|: residual %.3g N m, band edge %.3g N m\n",
              decisions, near_edge, exempt_decisions, worst_residual, worst_edge);
  for (int f = 0; f < kNumFamilies; ++f) {
    std::printf("  family %d: largest |fixed - double| residual %.3g N m, band edge %.3g N m\n", f, worst_family_res[f],
                worst_family_edge[f]);
  }
  std::printf("  state estimate: qd %.3g rad/s, qdd %.3g rad/s^2\n", worst_qd, worst_qdd);
  EXPECT_TRUE(any_collision) << "the run must contain collisions";
  EXPECT_LT(exempt_decisions, decisions / 10) << "the exemption must stay the exception";
  EXPECT_EQ(mismatches_outside_band, 0);
  EXPECT_LT(worst_residual, kErrorBand);
  EXPECT_LT(worst_edge, kErrorBand);
}

}  // namespace
}  // namespace tauguard::detector
