// Friction estimates per joint, evaluated once per cycle from the velocity estimate:
// Coulomb with separate C+ and C- (thesis eq. 2.7, 2.8) plus viscous, or LuGre (eq. 5.4 to
// 5.5) integrated per cycle by an implicit Euler step, which is stable at any bristle
// stiffness and sample time (an explicit step diverges once T sigma0 |qd| / s(qd) > 2,
// e.g. sigma0 = 1e4 N m/rad at 1 rad/s and 1 ms), or Gaz et al.'s sigmoid (sigmoid.hpp).
#pragma once

#include "detector/config.hpp"

namespace tauguard::detector {

template <class Arith>
struct FrictionState {
  typename Arith::Signal bristle_force{};  // w = sigma0 z, N m (LuGre only)
};

template <class Arith>
constexpr typename Arith::Signal coulomb_viscous(const FrictionConfig<Arith>& f, typename Arith::Signal qd, fx::Status& st) {
  using A = Arith;
  typename A::Signal c = A::zero();
  if (A::less(f.deadband, qd)) {
    c = f.coulomb_plus;
  } else if (A::less(qd, f.minus_deadband)) {
    c = f.coulomb_minus;
  }
  return A::add(c, A::scale(qd, f.viscous, st), st);
}

// a(|qd|) = T sigma0 / s(|qd|) by linear interpolation in the table; beyond its end the
// last entry (s(qd) has settled at Fc there).
template <class Arith>
constexpr typename Arith::Signal lugre_a(const FrictionConfig<Arith>& f, typename Arith::Signal speed, fx::Status& st) {
  using A = Arith;
  const typename A::Signal x = A::scale(speed, f.inv_table_step, st);
  if (!A::less(x, A::from_int(kLugreTableSize - 1))) return f.a_table[kLugreTableSize - 1];
  const int i = A::floor_index(x);
  const typename A::Signal w = A::fraction(x);
  const typename A::Signal d = A::sub(f.a_table[i + 1], f.a_table[i], st);
  return A::add(f.a_table[i], A::mul(d, w, st), st);
}

// LuGre (eq. 5.4 to 5.5) integrated over one cycle.
template <class Arith>
constexpr typename Arith::Signal lugre_step(const FrictionConfig<Arith>& f, FrictionState<Arith>& s,
                                            typename Arith::Signal qd, fx::Status& st) {
  using A = Arith;
  const typename A::Signal speed = A::abs(qd, st);
  const typename A::Signal den = A::add(A::from_int(1), A::mul(speed, lugre_a<Arith>(f, speed, st), st), st);
  const typename A::Signal num = A::add(s.bristle_force, A::scale(qd, f.t_sigma0, st), st);
  const typename A::Signal w_next = A::div_positive(num, den, st);
  const typename A::Signal damping = A::scale(A::sub(w_next, s.bristle_force, st), f.damping, st);
  s.bristle_force = w_next;
  return A::add(A::add(damping, w_next, st), A::scale(qd, f.sigma2, st), st);
}

// The tabulated laws, LuGre or Gaz et al.'s sigmoid (sigmoid.hpp: the law in the double
// twin, a table in fixed point), behind one out-of-line call, so that friction_step stays
// small enough to be inlined for the common Coulomb-viscous case and keeps one call however
// many laws there are. With LuGre and the sigmoid as two calls in it, the LWR's five-family
// step on the M4F, which uses neither, took 90 instructions more (9 640 against 9 550,
// bench-icount.sh, 2026-12-22).
template <class Arith>
[[gnu::noinline]] constexpr typename Arith::Signal tabulated_step(const FrictionConfig<Arith>& f, FrictionState<Arith>& s,
                                                                  typename Arith::Signal qd, fx::Status& st) {
  if (f.kind == FrictionKind::kSigmoid) return sigmoid_torque<Arith>(f.sigmoid, qd, st);
  return lugre_step<Arith>(f, s, qd, st);
}

template <class Arith>
constexpr typename Arith::Signal friction_step(const FrictionConfig<Arith>& f, FrictionState<Arith>& s,
                                               typename Arith::Signal qd, fx::Status& st) {
  using A = Arith;
  switch (f.kind) {
    case FrictionKind::kNone:
      return A::zero();
    case FrictionKind::kCoulombViscous:
      return coulomb_viscous<Arith>(f, qd, st);
    case FrictionKind::kLuGre:
    case FrictionKind::kSigmoid:
      return tabulated_step<Arith>(f, s, qd, st);
  }
  return A::zero();
}

}  // namespace tauguard::detector
