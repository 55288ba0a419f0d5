// Gaz et al.'s sigmoid friction (C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano,
// A. De Luca, IEEE RA-L 4(4):4147-4154, 2019, identified on the Franka Emika Panda):
//   tau(qd) = phi1 / (1 + exp(-phi2 (qd + phi3))) - phi1 / (1 + exp(-phi2 phi3)).
// With g(u) = 1/(1 + e^-u) - 1/2 = tanh(u/2) / 2 this is phi1 (g(phi2 (qd + phi3)) -
// g(phi2 phi3)): the halves cancel, and g is odd and the same for every joint and robot
// (the parameters only shift and scale its argument).
//
// Two evaluations live here: sigmoid_friction() is the law in double, the one the double
// twin of the detector and host_sim's plant both call (one formula, not copies); the
// fixed-point detector interpolates one table of g over u >= 0, made by the compiler and
// shared by every joint, with the sign applied last, so there is no exp at run time and its
// g is exactly odd in qd + phi3. docs/fixed-point.md ("The sigmoid friction")
// proves its error bound, sigmoid_error_bound() below; tests/firmware/test_detector_sigmoid.cpp
// checks it at every Q20 velocity of the Panda's joints.
#pragma once

#include <cstdint>

#include "detector/arith.hpp"
#include "detector/constexpr_exp.hpp"

namespace tauguard::detector {

// e^-a - 1 for a >= 0, to a few ulp of its own size: below 0.35 by its Taylor series without
// the leading 1 (exp(-a) - 1 would keep only the bits of a above the ulp of 1: at a = 1e-9,
// 8 significant digits), above by cexp, where the difference loses nothing (e^-a <= 0.71).
constexpr double exp_minus_one_neg(double a) {
  if (a >= 0.35) return config_detail::cexp(-a) - 1.0;
  double term = -a, sum = -a;
  for (int i = 2; i < 24; ++i) {
    term *= -a / i;
    sum += term;
  }
  return sum;
}

// g(u) = 1/(1 + e^-u) - 1/2 = tanh(u/2) / 2 in double, constexpr (the fixed table is made
// from it in the compiler), accurate relative to g itself at every u: on |u|, with
// m = e^-|u| - 1, g = -m / (2 (2 + m)). From |u| = 40 on, e^-|u| < 4.3e-18 is below half an
// ulp of 1, g is exactly 1/2 in double, and the exp is skipped.
constexpr double logistic_half(double u) {
  const double a = u < 0 ? -u : u;
  double g = 0.5;
  if (a < 40) {
    const double m = exp_minus_one_neg(a);
    g = -m / (2.0 * (2.0 + m));
  }
  return u < 0 ? -g : g;
}

// The law, N m: the torque the joint needs to move at qd (rad/s), zero at rest.
constexpr double sigmoid_friction(double phi1, double phi2, double phi3, double qd) {
  return phi1 * (logistic_half(phi2 * (qd + phi3)) - logistic_half(phi2 * phi3));
}

// The fixed-point table: g(i h) in Q20 for u = i h in [0, 16], h = 1/32. 513 entries, 2 KB of
// flash for every joint of every robot. Linear interpolation between the entries is within
// h^2/8 max|g''| = 1.175e-5 of g (max|g''| = 1/(6 sqrt 3) at u = ln(2 + sqrt 3)); beyond
// u = 16, g is within 1/(1 + e^16) = 1.13e-7 of 1/2 and the last entry stands for it.
inline constexpr int kSigmoidTableSize = 513;
inline constexpr int kSigmoidStepsPerUnit = 32;  // 1/h
inline constexpr double kSigmoidTableSpan = (kSigmoidTableSize - 1) / static_cast<double>(kSigmoidStepsPerUnit);

struct SigmoidTable {
  FixedArith::Signal g[kSigmoidTableSize] = {};
};

constexpr SigmoidTable make_sigmoid_table() {
  SigmoidTable t;
  for (int i = 0; i < kSigmoidTableSize; ++i) {
    t.g[i] = FixedArith::signal(logistic_half(static_cast<double>(i) / kSigmoidStepsPerUnit));
  }
  return t;
}

inline constexpr SigmoidTable kSigmoidTable = make_sigmoid_table();

// One joint's sigmoid in the detector's arithmetic. The double twin keeps the three phi and
// calls sigmoid_friction(); the fixed build keeps what its evaluation reads.
template <class Arith>
struct SigmoidConfig {
  using S = typename Arith::Signal;
  using C = typename Arith::Coef;
  C phi1{};   // N m
  C phi2{};   // s/rad (the double twin; the fixed build reads steps)
  S phi3{};   // rad/s
  C steps{};  // fixed: phi2 / h, table steps per rad/s of qd + phi3
  S limit{};  // fixed: span / phi2, the |qd + phi3| from which g is the table's last entry
  S rest{};   // fixed: g(phi2 phi3) as the table gives it, so that tau is exactly 0 at qd = 0
};

namespace sigmoid_detail {

// g(phi2 (qd + phi3)) in Q20 from the table. v = qd + phi3 and |v| are formed in int64, so
// neither can overflow whatever qd is; |v| is scaled only below the limit, where it is
// below 2048 rad/s and x = |v| phi2 / h below 513 steps, so no operation here can saturate.
constexpr FixedArith::Signal table_g(const SigmoidConfig<FixedArith>& c, FixedArith::Signal qd, fx::Status& st) {
  using A = FixedArith;
  const std::int64_t v = std::int64_t{qd.raw} + c.phi3.raw;
  const std::int64_t speed = v < 0 ? -v : v;
  A::Signal g = kSigmoidTable.g[kSigmoidTableSize - 1];
  if (speed < c.limit.raw) {
    const A::Signal x = A::scale(A::Signal{static_cast<std::int32_t>(speed)}, c.steps, st);
    const int i = A::floor_index(x);
    // x rounds up to the table's end only within a rounding of the limit, where g is the
    // last entry already.
    if (i < kSigmoidTableSize - 1) {
      const A::Signal lo = kSigmoidTable.g[i];
      const A::Signal rise = {kSigmoidTable.g[i + 1].raw - lo.raw};  // entries in [0, 1/2]: exact
      g = A::add(lo, A::mul(rise, A::fraction(x), st), st);
    }
  }
  return v < 0 ? A::Signal{-g.raw} : g;  // |g| <= 1/2: the negation is exact
}

}  // namespace sigmoid_detail

// phi2 >= 16/2047 s/rad keeps span / phi2 inside Q20 (below it the law is not saturated at
// 2047 rad/s; no joint has such a flat friction, the Panda's phi2 are 5 to 17 s/rad);
// |phi3| < 2048 rad/s is the signal range. Outside either, signal() clamps and the bound of
// sigmoid_error_bound() is not claimed.
template <class Arith>
constexpr SigmoidConfig<Arith> quantize_sigmoid(double phi1, double phi2, double phi3) {
  SigmoidConfig<Arith> c;
  c.phi1 = Arith::coef(phi1);
  c.phi2 = Arith::coef(phi2);
  c.phi3 = Arith::signal(phi3);
  if constexpr (Arith::kIsFixed) {
    c.steps = Arith::coef(phi2 * kSigmoidStepsPerUnit);
    c.limit = Arith::signal(kSigmoidTableSpan / phi2);
    fx::Status ignore{};  // table_g cannot saturate (above)
    c.rest = sigmoid_detail::table_g(c, Arith::zero(), ignore);
  }
  return c;
}

// tau(qd) in the arithmetic: the double twin evaluates the law, the fixed build interpolates.
template <class Arith>
constexpr typename Arith::Signal sigmoid_torque(const SigmoidConfig<Arith>& c, typename Arith::Signal qd,
                                                fx::Status& st) {
  if constexpr (Arith::kIsFixed) {
    const FixedArith::Signal g = sigmoid_detail::table_g(c, qd, st);
    // Both in [-1/2, 1/2]: the difference is exact; the product rounds once and saturates
    // only for phi1 >= 2048 N m.
    return FixedArith::scale(FixedArith::Signal{g.raw - c.rest.raw}, c.phi1, st);
  } else {
    return sigmoid_friction(c.phi1, c.phi2, c.phi3, qd);
  }
}

// The proven bound on |sigmoid_torque<FixedArith> - sigmoid_friction| at the same qd, N m,
// for phi2 >= 16/2047 s/rad and |phi3| < 2048 rad/s (docs/fixed-point.md, "The sigmoid
// friction", derives each term). One evaluation of g, inside the table:
//   h^2/8 max|g''| (linear interpolation) + 2^-21 (the entries' rounding) + 2^-21 (the
//   interpolation product's rounding) + 1/4 (max g') times the argument's error, which is
//   2^-21 phi2 (phi3 in Q20) + (16 + 2^-21 phi2) 2^-31 (phi2 / h to 31 bits) + 2^-26 (x
//   rounded to Q20, in steps of h);
// at the table's end (|qd + phi3| >= span / phi2, so phi2 |qd + phi3| >= 16 - 2^-20 phi2):
//   1/(1 + e^16) + 2^-21 (the last entry) + 1/4 2^-20 phi2;
// the larger of the two, plus 1e-15 for the double g of the table and of the reference.
// Then tau = phi1 (g1 - g0) with both g so bounded, |g1 - g0| <= 1, phi1 to 31 bits and the
// product rounded: phi1 (2 e_g + 2^-31) + 2^-21.
constexpr double sigmoid_error_bound(double phi1, double phi2) {
  constexpr double kHalfUnit = 1.0 / (1 << 21);     // half a unit of Q20
  constexpr double kCoef = kHalfUnit / (1 << 10);  // 2^-31: a coefficient's relative rounding
  constexpr double kH = 1.0 / kSigmoidStepsPerUnit;
  constexpr double kInterpolation = kH * kH / 8.0 / (6.0 * 1.7320508075688772);
  constexpr double kTail = 1.1253517471925912e-07;  // 1 / (1 + e^16)
  const double argument = kHalfUnit * phi2 + (16.0 + kHalfUnit * phi2) * kCoef + kHalfUnit * kH;
  const double inside = kInterpolation + 2.0 * kHalfUnit + argument / 4.0;
  const double end = kTail + kHalfUnit + 2.0 * kHalfUnit * phi2 / 4.0;
  const double e_g = (inside > end ? inside : end) + 1e-15;
  return phi1 * (2.0 * e_g + kCoef) + kHalfUnit;
}

}  // namespace tauguard::detector
