// Gaz et al.'s sigmoid friction in the detector (firmware/detector/sigmoid.hpp): the shared
// double law against the formula as published, the fixed-point table within its proven
// bound (sigmoid_error_bound, docs/fixed-point.md "The sigmoid friction") at every Q20
// velocity of the Panda's joints, and the checks that show the sweep can fail; then the
// friction inside the detector, in both arithmetics, compensating a plant that has it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "tauguard/firmware/detector/config.hpp"
#include "tauguard/firmware/detector/detector.hpp"
#include "tauguard/firmware/detector/friction.hpp"
#include "lwr4/lwr4_detector.hpp"
#include "tauguard/firmware/detector/sigmoid.hpp"
#include "support/detector_harness.hpp"
#include "support/robots.hpp"

namespace tauguard::detector {
namespace {

using S = FixedArith::Signal;

struct Phi {
  double phi1, phi2, phi3;
};

// The seven joints of robots/panda.yaml (Gaz et al.'s Table I).
std::vector<Phi> panda_sigmoids() {
  std::vector<Phi> out;
  for (const auto& j : test::shipped_robot("panda").joints) {
    EXPECT_TRUE(j.friction.sigmoid.has_value()) << j.name;
    if (j.friction.sigmoid) out.push_back({j.friction.sigmoid->phi1, j.friction.sigmoid->phi2, j.friction.sigmoid->phi3});
  }
  EXPECT_EQ(out.size(), 7u);
  return out;
}

// The formula exactly as Gaz et al. write it (and get_FrictionTorque.m computes it), with
// the library's exp: the reference that owes nothing to logistic_half.
double published(const Phi& p, double qd) {
  return p.phi1 / (1 + std::exp(-p.phi2 * (qd + p.phi3))) - p.phi1 / (1 + std::exp(-p.phi2 * p.phi3));
}

double to_double(S s) { return std::ldexp(static_cast<double>(s.raw), -FixedArith::kSignalFrac); }

// The fixed evaluation at every raw Q20 velocity from lo to hi in steps of stride, against
// the published formula at the same velocity.
struct Sweep {
  double worst = 0, worst_qd = 0;
  long count = 0;
  bool saturated = false, monotone = true, dissipative = true;
};
using FixedEval = std::function<S(S, fx::Status&)>;
Sweep sweep(const FixedEval& eval, const Phi& p, std::int64_t lo, std::int64_t hi, std::int64_t stride) {
  Sweep s;
  double previous = -1e300;
  for (std::int64_t r = lo; r <= hi; r += stride) {
    fx::Status st;
    const S qd{static_cast<std::int32_t>(r)};
    const double v = to_double(qd);
    const double tau = to_double(eval(qd, st));
    const double err = std::abs(tau - published(p, v));
    if (err > s.worst) {
      s.worst = err;
      s.worst_qd = v;
    }
    s.saturated |= st.saturated;
    s.monotone &= tau >= previous;
    s.dissipative &= tau * v >= 0;
    previous = tau;
    ++s.count;
  }
  return s;
}

FixedEval fixed_of(const SigmoidConfig<FixedArith>& c) {
  return [&c](S qd, fx::Status& st) { return sigmoid_torque<FixedArith>(c, qd, st); };
}

constexpr std::int64_t kFourRadS = std::int64_t{4} << FixedArith::kSignalFrac;

// The table is made by the compiler: its ends are exact, and a configuration quantised at
// compile time (as the MCU images do) has its rest value already.
static_assert(kSigmoidTable.g[0].raw == 0);
static_assert(kSigmoidTable.g[kSigmoidTableSize - 1].raw == 1 << 19);  // g(16) = 1/2 - 1.1e-7
inline constexpr auto kCompileTime =
    quantize_friction<FixedArith>({.kind = FrictionKind::kSigmoid, .phi1 = 0.54615, .phi2 = 5.1181, .phi3 = 0.039533}, 1e-3);
static_assert(kCompileTime.sigmoid.rest.raw > 0 && kCompileTime.sigmoid.rest.raw < 1 << 19);

}  // namespace

// logistic_half and sigmoid_friction (the double twin's and the plant's evaluation) are the
// published formula to rounding, zero at rest, with the limits and centre slope the docs give.
TEST(SigmoidFriction, SharedLawIsThePublishedFormula) {
  for (const Phi& p : panda_sigmoids()) {
    double worst = 0;
    for (int k = -400000; k <= 400000; ++k) {
      const double v = k * 1e-5;  // +-4 rad/s
      worst = std::max(worst, std::abs(sigmoid_friction(p.phi1, p.phi2, p.phi3, v) - published(p, v)));
    }
    EXPECT_LT(worst, 1e-15) << p.phi1;
    EXPECT_EQ(sigmoid_friction(p.phi1, p.phi2, p.phi3, 0.0), 0.0);
    const double s0 = 1 / (1 + std::exp(-p.phi2 * p.phi3));
    EXPECT_NEAR(sigmoid_friction(p.phi1, p.phi2, p.phi3, 1e3), p.phi1 * (1 - s0), 1e-15);
    EXPECT_NEAR(sigmoid_friction(p.phi1, p.phi2, p.phi3, -1e3), -p.phi1 * s0, 1e-15);
    const double h = 1e-6, centre = -p.phi3;
    const double slope = (sigmoid_friction(p.phi1, p.phi2, p.phi3, centre + h) -
                          sigmoid_friction(p.phi1, p.phi2, p.phi3, centre - h)) / (2 * h);
    EXPECT_NEAR(slope, p.phi1 * p.phi2 / 4, 1e-7 * p.phi1 * p.phi2);
  }
  // g itself: odd, 0 and 1/2 where it must be, no cancellation near 0 (tanh(u/2)/2).
  EXPECT_EQ(logistic_half(0.0), 0.0);
  EXPECT_EQ(logistic_half(-2.5), -logistic_half(2.5));
  EXPECT_EQ(logistic_half(60.0), 0.5);
  EXPECT_NEAR(logistic_half(1e-9) / 1e-9, 0.25, 1e-12);
  for (double u : {1e-6, 0.3, 1.31695789692482, 7.0, 20.0, 39.9}) EXPECT_NEAR(logistic_half(u), std::tanh(u / 2) / 2, 1.2e-16) << u;
}

// The fixed-point evaluation at every Q20 velocity within +-4 rad/s (beyond the table's end,
// 16 / phi2 + |phi3| <= 3.2 rad/s, for every joint: both branches) and at every 4099th
// over the whole Q20 range [-2048, 2048): within the proven bound of the published
// formula, never saturating, monotone and dissipative (tau qd >= 0, 0 at rest). The
// largest error is also at least a quarter of the bound: the proof is not loose.
TEST(SigmoidFriction, FixedStaysWithinItsProvenBoundAtEveryVelocity) {
  int joint = 0;
  for (const Phi& p : panda_sigmoids()) {
    ++joint;
    const auto c = quantize_sigmoid<FixedArith>(p.phi1, p.phi2, p.phi3);
    const double bound = sigmoid_error_bound(p.phi1, p.phi2);
    const Sweep near = sweep(fixed_of(c), p, -kFourRadS, kFourRadS, 1);
    const Sweep all = sweep(fixed_of(c), p, fx::kMin, fx::kMax, 4099);
    std::printf("joint %d (phi1 %.5g N m, phi2 %.5g s/rad): largest |fixed - double| %.3e N m at %.6f rad/s over %ld "
                "velocities, %.3e over the whole range; proven bound %.3e N m (%.0f %%)\n",
                joint, p.phi1, p.phi2, near.worst, near.worst_qd, near.count, all.worst, bound, 100 * near.worst / bound);
    ::testing::Test::RecordProperty("joint" + std::to_string(joint) + "_worst_nm", std::to_string(near.worst));
    ::testing::Test::RecordProperty("joint" + std::to_string(joint) + "_bound_nm", std::to_string(bound));
    EXPECT_EQ(near.count, 2 * kFourRadS + 1);
    EXPECT_LE(near.worst, bound) << "joint " << joint << " at " << near.worst_qd << " rad/s";
    EXPECT_LE(all.worst, bound) << "joint " << joint << " at " << all.worst_qd << " rad/s";
    EXPECT_GT(near.worst, bound / 4) << "joint " << joint;
    for (const Sweep& s : {near, all}) {
      EXPECT_FALSE(s.saturated) << "joint " << joint;
      EXPECT_TRUE(s.monotone) << "joint " << joint;
      EXPECT_TRUE(s.dissipative) << "joint " << joint;
    }
    fx::Status st;
    EXPECT_EQ(sigmoid_torque<FixedArith>(c, S{0}, st).raw, 0) << "exactly zero at rest";
    for (std::int32_t extreme : {fx::kMin, fx::kMin + 1, -1, 1, fx::kMax}) sigmoid_torque<FixedArith>(c, S{extreme}, st);
    EXPECT_FALSE(st.saturated);
  }
}

// The sweep's assertion can fail: a single velocity off by twice the bound is found where it
// is, and nearest-entry lookup (the table without its interpolation, off by up to h/8 =
// 3.9e-3 in g) is far outside the bound that linear interpolation meets.
TEST(SigmoidFriction, SweepCatchesAViolationOfTheBound) {
  const Phi p = panda_sigmoids().at(3);  // joint 4, the largest phi1
  const auto c = quantize_sigmoid<FixedArith>(p.phi1, p.phi2, p.phi3);
  const double bound = sigmoid_error_bound(p.phi1, p.phi2);
  const std::int32_t at = 1 << FixedArith::kSignalFrac;  // 1 rad/s
  const auto off = static_cast<std::int32_t>(std::ldexp(2 * bound, FixedArith::kSignalFrac));
  const FixedEval one_bad = [&](S qd, fx::Status& st) {
    S t = sigmoid_torque<FixedArith>(c, qd, st);
    if (qd.raw == at) t.raw += off;
    return t;
  };
  const Sweep s = sweep(one_bad, p, -kFourRadS, kFourRadS, 1);
  EXPECT_GT(s.worst, bound);
  EXPECT_EQ(s.worst_qd, 1.0);

  const FixedEval nearest = [&](S qd, fx::Status& st) {
    const std::int64_t v = std::int64_t{qd.raw} + c.phi3.raw;
    const std::int32_t speed = static_cast<std::int32_t>(std::min<std::int64_t>(v < 0 ? -v : v, c.limit.raw));
    const int i = std::min(FixedArith::round_index(FixedArith::scale(S{speed}, c.steps, st)), kSigmoidTableSize - 1);
    const std::int32_t g = v < 0 ? -kSigmoidTable.g[i].raw : kSigmoidTable.g[i].raw;
    return FixedArith::scale(S{g - c.rest.raw}, c.phi1, st);
  };
  const Sweep n = sweep(nearest, p, -kFourRadS, kFourRadS, 7);
  std::printf("nearest-entry lookup: largest error %.3e N m, %.0f times the bound\n", n.worst, n.worst / bound);
  EXPECT_GT(n.worst, 20 * bound);
}

// friction_step with FrictionKind::kSigmoid: the double twin returns the shared law itself,
// bit for bit; the fixed build its table, within the bound.
TEST(SigmoidFriction, FrictionStepEvaluatesTheKindInBothArithmetics) {
  for (const Phi& p : panda_sigmoids()) {
    const FrictionParameters fp{.kind = FrictionKind::kSigmoid, .phi1 = p.phi1, .phi2 = p.phi2, .phi3 = p.phi3};
    const auto fd = quantize_friction<DoubleArith>(fp, 1e-3);
    const auto ff = quantize_friction<FixedArith>(fp, 1e-3);
    FrictionState<DoubleArith> sd;
    FrictionState<FixedArith> sf;
    fx::Status st;
    for (double v : {-2.61, -0.3, -p.phi3, -1e-4, 0.0, 1e-4, 0.02, 0.5, 2.175}) {
      EXPECT_EQ(friction_step(fd, sd, v, st), sigmoid_friction(p.phi1, p.phi2, p.phi3, v)) << v;
      const S q = FixedArith::signal(v);
      EXPECT_NEAR(to_double(friction_step(ff, sf, q, st)), published(p, to_double(q)), sigmoid_error_bound(p.phi1, p.phi2))
          << v;
    }
    EXPECT_FALSE(st.saturated);
  }
}

// The detector (LWR model, torque sensors, module velocities) on a plant whose motor and
// link friction are Gaz's sigmoids: with the sigmoid configured on both observers, r and r_s
// stay at the noise-free level in both arithmetics, and each cycle's friction estimate is
// the law at the detector's own velocity (the twin: exactly; fixed: within the bound).
// Without friction configured the residuals show it, which makes the first check mean
// something.
TEST(SigmoidFriction, DetectorCompensatesASigmoidPlantInBothArithmetics) {
  constexpr int kN = 7;
  const auto robot = test::shipped_robot("lwr4");
  const std::vector<Phi> phi = panda_sigmoids();
  auto run = [&](auto arith, bool with_friction, double& worst_r, double& worst_estimate) {
    using A = decltype(arith);
    auto p = test::base_parameters_for<kN>(robot, 1e-3, 25.0);
    p->has_torque_sensors = true;
    for (int j = 0; j < kN; ++j) {
      const FrictionParameters f{.kind = with_friction ? FrictionKind::kSigmoid : FrictionKind::kNone,
                                 .phi1 = phi[j].phi1, .phi2 = phi[j].phi2, .phi3 = phi[j].phi3};
      p->motor_friction[j] = f;
      p->link_friction[j] = f;
    }
    auto cfg = std::make_unique<Config<A, kN>>(quantize<A>(*p));
    auto det = std::make_unique<Detector<A, models::lwr4::Model<A>>>(*cfg);
    test::SineTrajectory tr;
    for (int j = 0; j < kN; ++j) {
      tr.c[j] = 0.1 * j - 0.3;
      tr.a[j] = 0.5;
      tr.w[j] = 1.1 + 0.3 * j;  // up to 1.5 rad/s: through the sigmoid's steep part and its saturation
      tr.ph[j] = M_PI / 2;
    }
    worst_r = worst_estimate = 0;
    for (int k = 0; k < 6000; ++k) {
      double q[kN], qd[kN], qdd[kN], tau[kN];
      tr.state(k * 1e-3, q, qd, qdd);
      generated::lwr4::inverse_dynamics(q, qd, qdd, tau);
      Input<A, kN> in;
      in.sequence = static_cast<std::uint32_t>(k);
      for (int j = 0; j < kN; ++j) {
        const double f = sigmoid_friction(phi[j].phi1, phi[j].phi2, phi[j].phi3, qd[j]);
        in.q[j] = A::angle(q[j]);
        in.qd[j] = A::signal(qd[j]);
        in.qdd[j] = A::signal(qdd[j]);
        in.tau_m[j] = A::signal(tau[j] + f);  // tau_m carries the motor friction, tau_s the link's
        in.tau_s[j] = A::signal(tau[j] + f);
      }
      const auto& out = det->step(in);
      EXPECT_EQ(out.faults, 0u) << k;
      for (int j = 0; j < kN; ++j) {
        const double v = test::to_double<A>(out.qd[j]);
        if (with_friction) {
          const double exact = sigmoid_friction(phi[j].phi1, phi[j].phi2, phi[j].phi3, v);
          if constexpr (A::kIsFixed) {
            worst_estimate = std::max(worst_estimate, std::abs(test::to_double<A>(out.tau_fr[j]) - exact) /
                                                          sigmoid_error_bound(phi[j].phi1, phi[j].phi2));
          } else {
            EXPECT_EQ(out.tau_fr[j], exact);
            EXPECT_EQ(out.tau_fr_link[j], exact);
          }
        }
        if (k >= 500) {  // after the observers' start (5 / K_I)
          worst_r = std::max({worst_r, std::abs(test::to_double<A>(out.r[j])), std::abs(test::to_double<A>(out.r_s[j]))});
        }
      }
    }
  };
  double r_fixed = 0, est_fixed = 0, r_double = 0, est_double = 0, r_none = 0, est_none = 0;
  run(FixedArith{}, true, r_fixed, est_fixed);
  run(DoubleArith{}, true, r_double, est_double);
  run(DoubleArith{}, false, r_none, est_none);
  std::printf("largest |r|, |r_s| after 0.5 s: fixed %.3g N m, double %.3g N m, without the friction model %.3g N m; "
              "fixed friction estimate at most %.2f of its bound\n",
              r_fixed, r_double, r_none, est_fixed);
  EXPECT_LE(est_fixed, 1.0);
  // The model is the plant's: what is left is the observer's discretisation (the trapezoidal
  // rule on the model terms, below 2e-3 N m in any case: test_detector_observer.cpp) and, in
  // fixed point, the quantisation (docs/detector.md, "Fixed point against the twin").
  // Measured: 1.9e-6 and 5.6e-5 N m; the limits leave room for other trajectories' terms.
  EXPECT_LT(r_double, 1e-4);
  EXPECT_LT(r_fixed, 5e-4);
  EXPECT_GT(r_none, 0.5);     // the sigmoids' limits are 0.12 to 0.70 N m
}

}  // namespace tauguard::detector
