// Each threshold family of the detector against a direct double-precision transcription of
// its thesis equation, on inputs recorded from one run of the double detector with every
// family enabled. The transcriptions evaluate the convolutions K_I int_0^t e^{-K_I(t-u)}
// x(u) du as sums over the whole recorded history (trapezoidal in u, O(n^2)), not by the
// detector's recursion, and look the tables up from the velocity themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "tauguard/firmware/detector/detector.hpp"
#include "lwr4/lwr4_detector.hpp"
#include "support/detector_harness.hpp"
#include "support/robots.hpp"

namespace tauguard::detector {
namespace {

constexpr int kN = 7;
constexpr double kT = 1e-3;
constexpr int kCycles = 1500;
using Det = Detector<DoubleArith, models::lwr4::Model<DoubleArith>>;

struct Recording {
  std::unique_ptr<Parameters<kN>> params;
  std::vector<Input<DoubleArith, kN>> inputs;
  std::vector<Output<DoubleArith, kN>> outputs;
};

double table_value(int b, int j, double scale) { return scale * std::sin(0.05 * b + j) + 0.01 * b; }

const Recording& recording() {
  static const Recording rec = [] {
    Recording r;
    const auto robot = test::shipped_robot("lwr4");
    r.params = test::base_parameters_for<kN>(robot, kT, 20.0);
    Parameters<kN>& p = *r.params;
    p.has_torque_sensors = true;
    p.use_module_velocity = true;
    p.use_module_acceleration = true;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int j = 0; j < kN; ++j) {
      p.observer_gain[j] = 15.0 + 2.0 * j;  // per-joint gains
      p.motor_friction[j] = {.kind = FrictionKind::kCoulombViscous, .coulomb_plus = 0.3 + 0.1 * j,
                             .coulomb_minus = -0.35 - 0.1 * j, .viscous = 0.2};
      p.link_friction[j] = {.kind = FrictionKind::kCoulombViscous, .coulomb_plus = 0.5, .coulomb_minus = -0.5};
      for (int f = 0; f < kNumFamilies; ++f) p.enabled[f][j] = true;
      p.constant_beta[j] = 0.5 + 0.1 * j;
      p.constant_sensor_beta[j] = 0.4;
      p.velocity_gamma[j] = 0.01 * u(rng);
      p.velocity_sensor_gamma[j] = 0.01 * u(rng);
      for (int b = 0; b < kMaxVelocityBins; ++b) {
        p.velocity_table[j].model_error[b] = table_value(b, j, 0.4);
        p.velocity_table[j].lower[b] = -0.3 - 0.1 * table_value(b, j, 1);
        p.velocity_table[j].upper[b] = 0.3 + 0.1 * table_value(b, j, 1);
        p.velocity_sensor_table[j].model_error[b] = table_value(b, j, -0.3);
        p.velocity_sensor_table[j].lower[b] = -0.8;
        p.velocity_sensor_table[j].upper[b] = 0.9 + 0.1 * table_value(b, j, 1);
      }
      p.tv_alpha[j] = 0.3 + 0.05 * j;
      p.tv_gamma[j] = 0.05 * u(rng);
      p.tv_eps_fr[j] = 1.5 * u(rng);
      p.tv_lwr_variant[j] = j % 2 == 1;  // eq. 5.39 on joints 2, 4, 6
      p.tv_lwr_c[j] = 0.4 + 0.05 * j;
      p.model_band_constant[j] = 0.2;
    }
    p.velocity_bin_width = 0.06;
    p.velocity_bins = 101;
    test::SineTrajectory tr;
    for (int j = 0; j < kN; ++j) {
      tr.c[j] = 0.1 * j;
      tr.a[j] = 0.5;
      tr.w[j] = 1.3 + 0.4 * j;
      tr.ph[j] = 0.2 * j;
    }
    const auto cfg = std::make_unique<Config<DoubleArith, kN>>(quantize<DoubleArith>(p));
    Det det(*cfg);
    for (int k = 0; k < kCycles; ++k) {
      const double t = k * kT;
      double q[kN], qd[kN], qdd[kN], tau[kN];
      tr.state(t, q, qd, qdd);
      generated::lwr4::inverse_dynamics(q, qd, qdd, tau);
      Input<DoubleArith, kN> in;
      in.sequence = static_cast<std::uint32_t>(k);
      for (int j = 0; j < kN; ++j) {
        in.q[j] = q[j];
        in.qd[j] = qd[j];
        in.qdd[j] = qdd[j];
        // A model error that grows with the load, so that every residual moves.
        const FrictionParameters& f = p.motor_friction[j];
        const double friction = (qd[j] > f.deadband ? f.coulomb_plus : (qd[j] < -f.deadband ? f.coulomb_minus : 0.0)) +
                                f.viscous * qd[j];
        in.tau_m[j] = 1.05 * tau[j] + friction + 0.3 * std::sin(3 * t + j);
        in.tau_s[j] = 0.97 * tau[j] - 0.2 * std::cos(2 * t + j);
      }
      r.inputs.push_back(in);
      r.outputs.push_back(det.step(in));
    }
    return r;
  }();
  return rec;
}

// K_I int_0^{t_k} e^{-K_I (t_k - u)} x(u) du by the trapezoidal rule over the samples.
double lag_direct(const std::vector<double>& x, int k, double gain) {
  double s = 0;
  for (int i = 1; i <= k; ++i) {
    s += 0.5 * kT * (std::exp(-gain * (k - i) * kT) * x[i] + std::exp(-gain * (k - i + 1) * kT) * x[i - 1]);
  }
  return gain * s;
}

// h (eq. 5.30 / 4.26) with p(0) subtracted as in eq. 4.3:
// h = K_I [p - p(0) - int e^{-K_I(t-u)} (K_I (p - p(0)) + C'qd - g) du].
std::vector<double> h_direct(int j, double gain) {
  std::vector<double> p(kCycles), m(kCycles), h(kCycles);
  for (int k = 0; k < kCycles; ++k) {
    const auto& in = recording().inputs[k];
    double terms[3 * kN];
    generated::lwr4::observer_terms(in.q, in.qd, terms);
    p[k] = terms[j];
    m[k] = terms[kN + j] - terms[2 * kN + j];
  }
  std::vector<double> x(kCycles);
  for (int k = 0; k < kCycles; ++k) x[k] = gain * (p[k] - p[0]) + m[k];
  for (int k = 0; k < kCycles; ++k) h[k] = gain * (p[k] - p[0]) - lag_direct(x, k, gain);
  return h;
}

int bin_of(double qd, const Parameters<kN>& p) {
  const int half = p.velocity_bins / 2;
  int b = static_cast<int>(std::floor(qd / p.velocity_bin_width + 0.5)) + half;
  return std::clamp(b, 0, p.velocity_bins - 1);
}

double coulomb(const FrictionParameters& f, double qd) {
  const double c = qd > f.deadband ? f.coulomb_plus : (qd < -f.deadband ? f.coulomb_minus : 0.0);
  return c + f.viscous * qd;
}

// Tolerance: the two quadratures differ by O((K_I T)^2) of the convolved signal.
constexpr double kTol = 2e-3;

TEST(DetectorFamilies, HMatchesEquation5_30) {
  const auto& rec = recording();
  for (int j = 0; j < kN; ++j) {
    const auto h = h_direct(j, rec.params->observer_gain[j]);
    for (int k = 0; k < kCycles; ++k) ASSERT_NEAR(rec.outputs[k].h[j], h[k], kTol * (1 + std::abs(h[k]))) << j << " " << k;
  }
}

TEST(DetectorFamilies, ConstantBandsAreBeta) {
  const auto& rec = recording();
  for (int k = 0; k < kCycles; k += 7) {
    for (int j = 0; j < kN; ++j) {
      const auto& o = rec.outputs[k];
      EXPECT_EQ(o.upper[int(Family::kConstant)][j], rec.params->constant_beta[j]);
      EXPECT_EQ(o.lower[int(Family::kConstant)][j], -rec.params->constant_beta[j]);
      EXPECT_EQ(o.upper[int(Family::kConstantSensor)][j], rec.params->constant_sensor_beta[j]);
      const bool crossed = std::abs(o.r[j]) > rec.params->constant_beta[j];
      EXPECT_EQ((o.crossed[j] & family_bit(Family::kConstant)) != 0, crossed);
      const bool crossed_s = std::abs(o.r_s[j]) > rec.params->constant_sensor_beta[j];
      EXPECT_EQ((o.crossed[j] & family_bit(Family::kConstantSensor)) != 0, crossed_s);
    }
  }
}

// Eq. 4.35/4.36: UT = U(qd) + gamma h + K_I e * tau_fme(qd), LT likewise with L;
// eq. 4.38/4.39: UT_s = U_s(qd) + gamma_s h_s - K_I e * tau_sfe(qd), with h_s = h (4.47).
TEST(DetectorFamilies, VelocityBandsMatchEquations4_35To4_39) {
  const auto& rec = recording();
  const Parameters<kN>& p = *rec.params;
  for (int j = 0; j < kN; ++j) {
    const double gain = p.observer_gain[j];
    const auto h = h_direct(j, gain);
    std::vector<double> fme(kCycles), sfe(kCycles);
    for (int k = 0; k < kCycles; ++k) {
      const int b = bin_of(rec.inputs[k].qd[j], p);
      fme[k] = p.velocity_table[j].model_error[b];
      sfe[k] = p.velocity_sensor_table[j].model_error[b];
    }
    for (int k = 1; k < kCycles; ++k) {
      const int b = bin_of(rec.inputs[k].qd[j], p);
      const double shift = p.velocity_gamma[j] * h[k] + lag_direct(fme, k, gain);
      const double shift_s = p.velocity_sensor_gamma[j] * h[k] - lag_direct(sfe, k, gain);
      const auto& o = rec.outputs[k];
      ASSERT_NEAR(o.upper[int(Family::kVelocity)][j], p.velocity_table[j].upper[b] + shift, kTol) << j << " " << k;
      ASSERT_NEAR(o.lower[int(Family::kVelocity)][j], p.velocity_table[j].lower[b] + shift, kTol) << j << " " << k;
      ASSERT_NEAR(o.upper[int(Family::kVelocitySensor)][j], p.velocity_sensor_table[j].upper[b] + shift_s, kTol);
      ASSERT_NEAR(o.lower[int(Family::kVelocitySensor)][j], p.velocity_sensor_table[j].lower[b] + shift_s, kTol);
    }
  }
}

// Eq. 5.33: b_2H/L = +-alpha + gamma h + eps_fr K_I e * tau_fr;
// eq. 5.39 (LWR):  b_2H/L = +-alpha + gamma h - C K_I e * sgn(qd).
TEST(DetectorFamilies, TimeVariantBandsMatchEquations5_33And5_39) {
  const auto& rec = recording();
  const Parameters<kN>& p = *rec.params;
  for (int j = 0; j < kN; ++j) {
    const double gain = p.observer_gain[j];
    const auto h = h_direct(j, gain);
    std::vector<double> fr(kCycles), sg(kCycles);
    for (int k = 0; k < kCycles; ++k) {
      const double qd = rec.inputs[k].qd[j];
      fr[k] = coulomb(p.motor_friction[j], qd);
      sg[k] = (qd > 0) - (qd < 0);
    }
    for (int k = 1; k < kCycles; ++k) {
      const double friction = p.tv_lwr_variant[j] ? -p.tv_lwr_c[j] * lag_direct(sg, k, gain)
                                                  : p.tv_eps_fr[j] * lag_direct(fr, k, gain);
      const double centre = p.tv_gamma[j] * h[k] + friction;
      const auto& o = rec.outputs[k];
      ASSERT_NEAR(o.upper[int(Family::kTimeVariant)][j], centre + p.tv_alpha[j], kTol) << j << " " << k;
      ASSERT_NEAR(o.lower[int(Family::kTimeVariant)][j], centre - p.tv_alpha[j], kTol) << j << " " << k;
      const bool crossed = o.r[j] > o.upper[int(Family::kTimeVariant)][j] || o.r[j] < o.lower[int(Family::kTimeVariant)][j];
      EXPECT_EQ((o.crossed[j] & family_bit(Family::kTimeVariant)) != 0, crossed);
    }
  }
}

// Eq. 3.16: tau_c = Y(q, qd, qdd) theta - tau_L + tau_fr (here inverse dynamics, the motor
// torque and the motor-side friction estimate).
// Eq. 3.36: B_c = model_band(q, qd, qdd) (generated; tests/codegen checks it against the
// sums of eq. 3.36) + |tau_L err| + |tau_fr err| + B_d (model_band_constant).
TEST(DetectorFamilies, ModelBasedBandIsEquation3_36) {
  const auto& rec = recording();
  for (int k = 0; k < kCycles; k += 3) {
    const auto& in = rec.inputs[k];
    double band[kN];
    generated::lwr4::model_band(in.q, in.qd, in.qdd, band);
    for (int j = 0; j < kN; ++j) {
      const double b = band[j] + rec.params->model_band_constant[j];
      const auto& o = rec.outputs[k];
      ASSERT_NEAR(o.upper[int(Family::kModelBased)][j], b, 1e-12 * b);
      ASSERT_NEAR(o.lower[int(Family::kModelBased)][j], -b, 1e-12 * b);
      EXPECT_EQ((o.crossed[j] & family_bit(Family::kModelBased)) != 0, std::abs(o.tau_c[j]) > b);
    }
  }
}

TEST(DetectorFamilies, DirectEstimateMatchesEquation3_16) {
  const auto& rec = recording();
  for (int k = 0; k < kCycles; k += 3) {
    const auto& in = rec.inputs[k];
    double tau[kN];
    generated::lwr4::inverse_dynamics(in.q, in.qd, in.qdd, tau);
    for (int j = 0; j < kN; ++j) {
      const double expected = tau[j] - in.tau_m[j] + coulomb(rec.params->motor_friction[j], in.qd[j]);
      ASSERT_NEAR(rec.outputs[k].tau_c[j], expected, 1e-9 * (1 + std::abs(expected)));
    }
  }
}

// With model_based_uses_sensor, tau_L is the torque sensor and tau_fr the link-side
// friction (the thesis's Chapter 3 setup on the LWR).
TEST(DetectorFamilies, DirectEstimateFromTheTorqueSensors) {
  const auto& rec = recording();
  Parameters<kN> p = *rec.params;
  p.model_based_uses_sensor = true;
  const auto cfg = std::make_unique<Config<DoubleArith, kN>>(quantize<DoubleArith>(p));
  Det det(*cfg);
  double max_diff_from_motor = 0;
  for (int k = 0; k < kCycles; ++k) {
    const auto& in = rec.inputs[k];
    const auto& o = det.step(in);
    double tau[kN];
    generated::lwr4::inverse_dynamics(in.q, in.qd, in.qdd, tau);
    for (int j = 0; j < kN; ++j) {
      const double expected = tau[j] - in.tau_s[j] + coulomb(p.link_friction[j], in.qd[j]);
      ASSERT_NEAR(o.tau_c[j], expected, 1e-9 * (1 + std::abs(expected)));
      max_diff_from_motor = std::max(max_diff_from_motor, std::abs(o.tau_c[j] - rec.outputs[k].tau_c[j]));
    }
  }
  EXPECT_GT(max_diff_from_motor, 0.1);  // the two choices really differ on this recording
  // Without torque sensors the flag has no effect.
  p.has_torque_sensors = false;
  EXPECT_FALSE(quantize<DoubleArith>(p).model_based_uses_sensor);
}

// The run must exercise the bands: per family, crossings and samples inside on some joints.
TEST(DetectorFamilies, RecordingExercisesEveryFamily) {
  const auto& rec = recording();
  for (int f = 0; f < kNumFamilies; ++f) {
    int crossed = 0;
    for (const auto& o : rec.outputs) {
      for (int j = 0; j < kN; ++j) crossed += (o.crossed[j] >> f) & 1;
    }
    EXPECT_GT(crossed, kCycles / 20) << "family " << f;
    EXPECT_LT(crossed, kCycles * kN - kCycles / 20) << "family " << f;
  }
}

}  // namespace
}  // namespace tauguard::detector
