// The first-order lag K_I / (s + K_I) of the thesis's convolutions
// K_I int_0^t exp(-K_I (t - u)) x(u) du, in discrete time:
//   y[k] = phi y[k-1] + (1 - phi) (x[k] + x[k-1]) / 2,   phi = exp(-K_I T),
// exact for an input that is linear over each sample interval (docs/detector.md). The
// integral starts at t = 0 with y = 0, as in the thesis.
//
// Computed in increment form, with w = (1 - phi) / 2 (the Config's lag_input):
//   y[k] = y[k-1] + w ((x[k] - y[k-1]) + (x[k-1] - y[k-1])),
// the same recursion (phi = 1 - 2w) with one product instead of two: one rounding per
// cycle, and a constant input is followed with no gain error at all (in the two-product
// form phi and w were quantised apart, so phi + 2w was 1 only to 30 bits). The differences
// are with the lag's own value, so they stay small while it follows its input; they can
// saturate (and raise the flag) only when the input is more than 1 024 units (N m) away.
#pragma once

#include "detector/config.hpp"

namespace tauguard::detector {

template <class Arith>
struct Lag {
  typename Arith::Signal y{}, x_prev{};

  // t = 0: the integral over [0, 0] is zero. The detector starts all its lags and observers
  // on its first fresh sample, in one place, so that step() tests no flag of its own.
  constexpr typename Arith::Signal start(typename Arith::Signal x) {
    x_prev = x;
    y = Arith::zero();
    return y;
  }

  constexpr typename Arith::Signal step(typename Arith::Weight input_weight, typename Arith::Signal x, fx::Status& st) {
    using A = Arith;
    y = A::add(y, A::weigh(A::add(A::sub(x, y, st), A::sub(x_prev, y, st), st), input_weight), st);
    x_prev = x;
    return y;
  }
};

// The generalized-momentum observer (eq. 4.4 and 4.9) as a lag of p' - u:
//   r = K_I/(s + K_I) (p' - u),  u = tau + C(q,qd)' qd - g(q) - tau_fr,
// which is eq. 4.3 (r = K_I [p - int (u + r) - p(0)]) differentiated. Discretely, with p'
// integrated exactly over the interval:
//   r[k] = phi r[k-1] + ((1 - phi) / T) (p[k] - p[k-1]) - (1 - phi) (u[k] + u[k-1]) / 2,
// in increment form like Lag (phi = 1 - 2w):
//   r[k] = r[k-1] + dp - w ((u[k] + r[k-1]) + (u[k-1] + r[k-1])).
// The state is r itself (bounded), never the growing integral of eq. 4.3, so it cannot
// overflow over a long run.
template <class Arith>
struct MomentumObserver {
  typename Arith::Signal r{}, u_prev{};

  // t = 0: r(0) = 0, and p(0) is subtracted from then on (eq. 4.3).
  constexpr typename Arith::Signal start(typename Arith::Signal u) {
    u_prev = u;
    r = Arith::zero();
    return r;
  }

  // dp: ((1 - phi) / T) (p[k] - p[k-1]), the momentum term, which the observers of one joint
  // share (MomentumDifference below: computed once for the three of them).
  constexpr typename Arith::Signal step(typename Arith::Weight input_weight, typename Arith::Signal dp,
                                        typename Arith::Signal u, fx::Status& st) {
    using A = Arith;
    const typename A::Signal du = A::weigh(A::add(A::add(u, r, st), A::add(u_prev, r, st), st), input_weight);
    r = A::sub(A::add(r, dp, st), du, st);
    u_prev = u;
    return r;
  }
};

// The observers' momentum term ((1 - phi) / T) (p[k] - p[k-1]) of one joint; none on the
// first sample, where the observers start (and do not read it).
template <class Arith>
struct MomentumDifference {
  typename Arith::Signal p_prev{};

  constexpr void start(typename Arith::Signal p) { p_prev = p; }

  constexpr typename Arith::Signal step(typename Arith::Coef p_gain, typename Arith::Signal p, fx::Status& st) {
    using A = Arith;
    const typename A::Signal dp = A::scale(A::sub(p, p_prev, st), p_gain, st);
    p_prev = p;
    return dp;
  }
};

}  // namespace tauguard::detector
