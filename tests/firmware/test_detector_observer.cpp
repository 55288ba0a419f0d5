// The momentum observers of the detector against the thesis: with an exact model r follows
// K_I/(s + K_I) tau_c (eq. 3.6, 4.3) for step and sinusoidal external torques, in both
// arithmetics; with a model error r equals the error terms of eq. 4.12, computed here
// independently by fine-step convolution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "tauguard/firmware/detector/detector.hpp"
#include "lwr4/lwr4_detector.hpp"
#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "support/detector_harness.hpp"
#include "support/model_eval.hpp"
#include "support/robots.hpp"

namespace tauguard::detector {
namespace {

constexpr int kN = 7;
constexpr double kT = 1e-3;
constexpr double kKI = 20.0;

test::SineTrajectory lwr_trajectory() {
  test::SineTrajectory tr;
  const double a[kN] = {0.6, 0.4, 0.5, 0.5, 0.6, 0.5, 0.8};
  const double w[kN] = {1.1, 1.7, 1.3, 2.1, 1.9, 2.3, 2.9};
  for (int j = 0; j < kN; ++j) {
    tr.c[j] = 0.1 * (j + 1) * (j % 2 ? -1 : 1);
    tr.a[j] = a[j];
    tr.w[j] = w[j];
    tr.ph[j] = 0.3 * j;
  }
  return tr;
}

template <class Arith>
struct Run {
  using Model = models::lwr4::Model<Arith>;
  using Det = Detector<Arith, Model>;
  std::unique_ptr<Config<Arith, kN>> cfg;
  std::unique_ptr<Det> det;
  explicit Run(const Parameters<kN>& p)
      : cfg(std::make_unique<Config<Arith, kN>>(quantize<Arith>(p))), det(std::make_unique<Det>(*cfg)) {}
};

// The state of the exact robot and the motor torque that makes it follow the trajectory
// against the external torque tau_c (M qdd + C qd + g = tau_m + tau_c, no friction).
template <class Arith>
Input<Arith, kN> exact_input(const test::SineTrajectory& tr, double t, const double (&tau_c)[kN], std::uint32_t seq) {
  double q[kN], qd[kN], qdd[kN], tau[kN];
  tr.state(t, q, qd, qdd);
  generated::lwr4::inverse_dynamics(q, qd, qdd, tau);
  Input<Arith, kN> in;
  in.sequence = seq;
  for (int j = 0; j < kN; ++j) {
    in.q[j] = Arith::angle(q[j]);
    in.qd[j] = Arith::signal(qd[j]);
    in.qdd[j] = Arith::signal(qdd[j]);
    in.tau_m[j] = Arith::signal(tau[j] - tau_c[j]);
  }
  return in;
}

template <class Arith>
class ObserverTest : public ::testing::Test {};
using Arithmetics = ::testing::Types<DoubleArith, FixedArith>;
TYPED_TEST_SUITE(ObserverTest, Arithmetics);

// A 5 N m step on joint 2 (mid-interval, so that the sampled torque's integral is the
// continuous one's) and -3 N m on joint 6.
TYPED_TEST(ObserverTest, StepExternalTorqueIsFilteredFirstOrder) {
  const auto robot = test::shipped_robot("lwr4");
  auto p = test::base_parameters_for<kN>(robot, kT, kKI);
  Run<TypeParam> run(*p);
  const test::SineTrajectory tr = lwr_trajectory();
  const double t0 = 0.5005, h[kN] = {0, 5.0, 0, 0, 0, -3.0, 0};
  double worst = 0;
  for (int k = 0; k <= 1500; ++k) {
    const double t = k * kT;
    double tau_c[kN];
    for (int j = 0; j < kN; ++j) tau_c[j] = t < t0 ? 0.0 : h[j];
    const auto& out = run.det->step(exact_input<TypeParam>(tr, t, tau_c, static_cast<std::uint32_t>(k)));
    ASSERT_EQ(out.faults, 0u) << "cycle " << k;
    for (int j = 0; j < kN; ++j) {
      const double ref = test::lag_step(kKI, h[j], t0, t);
      worst = std::max(worst, std::abs(test::to_double<TypeParam>(out.r[j]) - ref));
    }
  }
  // 1 % of the step (the bound); the discretisation is exact for this input up to
  // the trapezoidal rule on the model terms, so the error is far smaller.
  EXPECT_LT(worst, 0.01 * 5.0);
  EXPECT_LT(worst, 2e-3) << "worse than the discretisation analysis (docs/detector.md) predicts";
}

TYPED_TEST(ObserverTest, SinusoidalExternalTorqueIsFilteredFirstOrder) {
  const auto robot = test::shipped_robot("lwr4");
  auto p = test::base_parameters_for<kN>(robot, kT, kKI);
  Run<TypeParam> run(*p);
  const test::SineTrajectory tr = lwr_trajectory();
  const double amp[kN] = {4, 6, 3, 4, 1.5, 1, 0.5};
  const double w = 2 * M_PI * 1.5;  // 1.5 Hz, near the lag's corner (K_I = 20 rad/s)
  double worst_rel = 0;
  for (int k = 0; k <= 3000; ++k) {
    const double t = k * kT;
    double tau_c[kN];
    for (int j = 0; j < kN; ++j) tau_c[j] = amp[j] * std::sin(w * t);
    const auto& out = run.det->step(exact_input<TypeParam>(tr, t, tau_c, static_cast<std::uint32_t>(k)));
    ASSERT_EQ(out.faults, 0u) << "cycle " << k;
    for (int j = 0; j < kN; ++j) {
      const double ref = test::lag_sine(kKI, amp[j], w, t);
      worst_rel = std::max(worst_rel, std::abs(test::to_double<TypeParam>(out.r[j]) - ref) / amp[j]);
    }
  }
  EXPECT_LT(worst_rel, 0.01);
}

// Model error: the robot is the LWR with every link 12 % heavier and its inertia 8 %
// larger, and has Coulomb friction the detector does not model. Eq. 4.12 with tau_m exact
// and tau_d = 0:  r~ = K_I [p~ - K_I e^{-K_I t} * p~] - K_I e^{-K_I t} * (v~ - g~ - tau~_fr),
// p~ = p_model - p_true, v~ = (C' qd)_model - (C' qd)_true, g~, tau~_fr = 0 - tau_fr,true.
// The convolutions are integrated here on a 20x finer grid with the trapezoidal rule.
TYPED_TEST(ObserverTest, ModelErrorResidualMatchesEquation4_12) {
  auto truth = test::shipped_robot("lwr4");
  for (auto& link : truth.links) {
    link.mass *= 1.12;
    link.inertia_com *= 1.08;
  }
  const dynamics::DerivedModel true_model = dynamics::derive(truth);
  test::ModelEval eval(true_model);
  const auto robot = test::shipped_robot("lwr4");
  auto p = test::base_parameters_for<kN>(robot, kT, kKI);
  Run<TypeParam> run(*p);
  const test::SineTrajectory tr = lwr_trajectory();
  const double coulomb[kN] = {0.8, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1};
  const auto smooth_sign = [](double v) { return std::tanh(v / 0.05); };  // friction of the truth

  const int kSub = 20;
  const double h = kT / kSub;
  const int kCycles = 2000;
  // Fine-grid signals: p~ and w~ = v~ - g~ - tau~_fr per joint.
  std::vector<std::array<double, kN>> pe(kCycles * kSub + 1), we(kCycles * kSub + 1);
  for (int i = 0; i <= kCycles * kSub; ++i) {
    const double t = i * h;
    Eigen::VectorXd q(kN), qd(kN);
    double qa[kN], qda[kN];
    for (int j = 0; j < kN; ++j) {
      qa[j] = q[j] = tr.q(j, t);
      qda[j] = qd[j] = tr.qd(j, t);
    }
    const Eigen::VectorXd pt = eval("momentum", q, qd), vt = eval("coriolis_transpose_qd", q, qd),
                          gt = eval("gravity", q);
    double terms[3 * kN];
    generated::lwr4::observer_terms(qa, qda, terms);
    for (int j = 0; j < kN; ++j) {
      pe[i][j] = terms[j] - pt[j];
      we[i][j] = (terms[kN + j] - vt[j]) - (terms[2 * kN + j] - gt[j]) + coulomb[j] * smooth_sign(qda[j]);
    }
  }
  double conv_p[kN] = {}, conv_w[kN] = {};  // e^{-K_I t} * x by the trapezoidal rule
  double worst = 0, peak = 0;
  const double decay = std::exp(-kKI * h);
  for (int k = 0; k <= kCycles; ++k) {
    const double t = k * kT;
    if (k > 0) {
      for (int i = (k - 1) * kSub + 1; i <= k * kSub; ++i) {
        for (int j = 0; j < kN; ++j) {
          conv_p[j] = conv_p[j] * decay + 0.5 * h * (pe[i][j] + decay * pe[i - 1][j]);
          conv_w[j] = conv_w[j] * decay + 0.5 * h * (we[i][j] + decay * we[i - 1][j]);
        }
      }
    }
    // The true plant's motor torque: inverse dynamics of the truth plus its friction.
    Eigen::VectorXd q(kN), qd(kN), qdd(kN);
    for (int j = 0; j < kN; ++j) {
      q[j] = tr.q(j, t);
      qd[j] = tr.qd(j, t);
      qdd[j] = tr.qdd(j, t);
    }
    const Eigen::VectorXd tau = eval("inverse_dynamics", q, qd, qdd);
    Input<TypeParam, kN> in;
    in.sequence = static_cast<std::uint32_t>(k);
    for (int j = 0; j < kN; ++j) {
      in.q[j] = TypeParam::angle(q[j]);
      in.qd[j] = TypeParam::signal(qd[j]);
      in.qdd[j] = TypeParam::signal(qdd[j]);
      in.tau_m[j] = TypeParam::signal(tau[j] + coulomb[j] * smooth_sign(qd[j]));
    }
    const auto& out = run.det->step(in);
    ASSERT_EQ(out.faults, 0u) << "cycle " << k;
    const int i = k * kSub;
    for (int j = 0; j < kN; ++j) {
      // p(0) is subtracted (eq. 4.3); eq. 4.12 ignores it: use p~(t) - p~(0) and its
      // convolution, which the thesis calls the transient of p(0).
      const double p0 = pe[0][j];
      const double conv_p0 = p0 * (1 - std::exp(-kKI * t)) / kKI;
      const double ref = kKI * ((pe[i][j] - p0) - kKI * (conv_p[j] - conv_p0)) - kKI * conv_w[j];
      worst = std::max(worst, std::abs(test::to_double<TypeParam>(out.r[j]) - ref));
      peak = std::max(peak, std::abs(ref));
    }
  }
  EXPECT_GT(peak, 1.0) << "the model error should be visible";
  EXPECT_LT(worst, 0.01 * peak);
}

// Samples lost on the bus (a sequence jump of 2 to kMaxBridgedGap periods): a fault, and
// the estimates (differentiated velocity and acceleration, the observers' lags) step over
// the whole gap, so that afterwards the residual is what it would have been without the
// loss. The control: the same samples numbered consecutively, so that the detector steps
// each gap as one period, leave an error many times larger.
TYPED_TEST(ObserverTest, LostSamplesAreSteppedOverTheWholeGap) {
  const auto robot = test::shipped_robot("lwr4");
  auto p = test::base_parameters_for<kN>(robot, kT, kKI);
  p->use_module_velocity = false;  // differentiated angles, as over the CAN bus
  p->use_module_acceleration = false;
  Run<TypeParam> full(*p), lossy(*p), unaware(*p);
  const test::SineTrajectory tr = lwr_trajectory();
  const double none[kN] = {};
  const auto lost = [](int k) { return k == 700 || k == 1200 || k == 1201 || (k >= 1700 && k <= 1702); };
  double worst_bridged = 0, worst_unaware = 0;
  std::uint32_t unaware_sequence = 0;
  int jumps = 0;
  for (int k = 0; k <= 2500; ++k) {
    const auto in = exact_input<TypeParam>(tr, k * kT, none, static_cast<std::uint32_t>(k + 1));
    const auto& f = full.det->step(in);
    if (lost(k)) continue;
    const auto& l = lossy.det->step(in);
    auto renumbered = in;
    renumbered.sequence = ++unaware_sequence;
    const auto& u = unaware.det->step(renumbered);
    const bool after_loss = lost(k - 1);
    EXPECT_EQ((l.faults & kFaultSequenceJump) != 0, after_loss) << "cycle " << k;
    jumps += after_loss ? 1 : 0;
    if (k < 100) continue;  // the differentiators start from rest: implausible at first
    ASSERT_EQ(l.faults & ~kFaultSequenceJump, 0u) << "cycle " << k;  // (the unaware one sees implausible
                                                                       // accelerations after a gap)
    for (int j = 0; j < kN; ++j) {
      const double r_full = test::to_double<TypeParam>(f.r[j]);
      worst_bridged = std::max(worst_bridged, std::abs(test::to_double<TypeParam>(l.r[j]) - r_full));
      worst_unaware = std::max(worst_unaware, std::abs(test::to_double<TypeParam>(u.r[j]) - r_full));
    }
  }
  EXPECT_EQ(jumps, 3);
  std::printf("lost samples: residual error %.4f N m stepped over the gap, %.4f N m stepped as one period\n",
              worst_bridged, worst_unaware);
  EXPECT_LT(worst_bridged, 0.05);
  EXPECT_GT(worst_unaware, 10 * worst_bridged);
}

}  // namespace
}  // namespace tauguard::detector
