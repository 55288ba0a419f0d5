// The two arithmetics the detector is written in: FixedArith (integer-only, the MCU build)
// and DoubleArith (its double-precision twin for host comparison). The detector is one
// template over these; every operation it does goes through the functions below, so the
// two builds run the same code and differ only in how a number is stored and rounded.
//
// FixedArith formats (stated in the names, after CMSIS-DSP):
//   Signal  Q20 on int32: torques (N m), momenta (N m s), velocities (rad/s),
//           accelerations (rad/s^2); range [-2048, 2048), resolution 2^-20 = 9.5e-7.
//   Coef    a constant with its own format (raw, frac), chosen when the constant is made
//           so that it keeps 30 significant bits; products round once into Q20.
//   Angle   Q28 on int32 (rad, [-8, 8)), the generated model's input format.
//   Weight  Q32 on int32, [0, 1/2): the lags' and observers' input weights w = (1 - phi)/2.
//           A fixed format, so that a weighted signal is the high word of one product
//           (SMULL and an add on a Cortex-M); 2^-32 is a relative resolution of 2e-8 at
//           w = 0.0125 (K_I = 25/s at 1 kHz) and 5e-6 at w = 5e-5 (K_I = 0.1/s).
// Every store rounds to nearest and saturates into the caller's fx::Status; the detector
// turns a raised flag into a fault in the same cycle (a saturation is never silent).
//
// signal() and coef() take a double: they are constexpr so that a configuration for the MCU
// is built at compile time (inline constexpr variables), and no floating point is emitted
// into the fixed-point build (tests/firmware/detector_integer_only.cpp checks that).
#pragma once

#include <cstdint>

#include "fixed/q_format.hpp"

namespace tauguard::detector {

struct FixedArith {
  static constexpr int kSignalFrac = 20;
  static constexpr int kAngleFrac = 28;
  static constexpr bool kIsFixed = true;

  struct Signal {
    std::int32_t raw = 0;
  };
  struct Coef {
    std::int32_t raw = 0;
    std::int8_t frac = 0;
  };
  using Angle = std::int32_t;
  struct Weight {
    std::int32_t raw = 0;
  };

  static constexpr std::int64_t round_to_int64(double v) {
    return static_cast<std::int64_t>(v >= 0 ? v + 0.5 : v - 0.5);
  }
  static constexpr std::int32_t clamp32(std::int64_t v) {
    return v > fx::kMax ? fx::kMax : (v < fx::kMin ? fx::kMin : static_cast<std::int32_t>(v));
  }
  static constexpr Signal signal(double v) {
    double s = v;
    for (int i = 0; i < kSignalFrac; ++i) s *= 2.0;
    return {clamp32(round_to_int64(s))};
  }
  static constexpr Angle angle(double v) {
    double s = v;
    for (int i = 0; i < kAngleFrac; ++i) s *= 2.0;
    return clamp32(round_to_int64(s));
  }
  // The finest format in which |v| fits in 31 bits (so that 2^30 <= |raw| < 2^31 for
  // v != 0), at most Q60 so that products with a Q20 signal shift by at most 60. Zero has
  // no format of its own; it gets kZeroCoefFrac, with which its products (0 in any format)
  // take mul_dyn's high-word form instead of the general one.
  static constexpr int kZeroCoefFrac = 40;
  static constexpr Coef coef(double v) {
    if (v == 0) return {0, kZeroCoefFrac};
    int frac = 30;
    double m = v < 0 ? -v : v;
    while (m >= 2.0 && frac > -30) {
      m /= 2.0;
      --frac;
    }
    while (m < 1.0 && frac < 60) {
      m *= 2.0;
      ++frac;
    }
    double s = v;
    if (frac >= 0) {
      for (int i = 0; i < frac; ++i) s *= 2.0;
    } else {
      for (int i = 0; i < -frac; ++i) s /= 2.0;
    }
    std::int64_t r = round_to_int64(s);
    if (r > fx::kMax || r < fx::kMin) {  // rounding crossed 2^31: one bit coarser
      r = round_to_int64(s / 2.0);
      --frac;
    }
    return {static_cast<std::int32_t>(r), static_cast<std::int8_t>(frac)};
  }

  // w in [0, 1/2] in Q32, rounded; 1/2 itself (a pole phi that underflowed to 0) is one
  // unit below it.
  static constexpr Weight weight(double w) {
    double s = w;
    for (int i = 0; i < 32; ++i) s *= 2.0;
    return {clamp32(round_to_int64(s))};
  }

  static constexpr Signal saturated_like(Signal a, fx::Status& st) {
    st.saturated = true;
    return {a.raw < 0 ? fx::kMin : fx::kMax};
  }
  static constexpr Signal zero() { return {0}; }
  static constexpr Coef coef_half() { return {std::int32_t{1} << 30, 31}; }
  // Sums in int32 with the overflow flag (ADDS, BVS on a Cortex-M: no 64-bit sum to compare).
  // An overflowing sum of a and b has a's sign (both share it); a difference that overflows
  // has a's sign too (b's is the other): that is the side it saturates to.
  static constexpr Signal add(Signal a, Signal b, fx::Status& st) {
    std::int32_t s = 0;
    if (__builtin_add_overflow(a.raw, b.raw, &s)) [[unlikely]] return saturated_like(a, st);
    return {s};
  }
  static constexpr Signal sub(Signal a, Signal b, fx::Status& st) {
    std::int32_t s = 0;
    if (__builtin_sub_overflow(a.raw, b.raw, &s)) [[unlikely]] return saturated_like(a, st);
    return {s};
  }
  static constexpr Signal neg(Signal a, fx::Status& st) {
    if (a.raw == fx::kMin) [[unlikely]] {
      st.saturated = true;
      return {fx::kMax};
    }
    return {-a.raw};
  }
  static constexpr Signal abs(Signal a, fx::Status& st) { return a.raw < 0 ? neg(a, st) : a; }
  static constexpr Signal scale(Signal a, Coef c, fx::Status& st) {
    return {fx::mul_dyn(a.raw, c.raw, kSignalFrac, c.frac, kSignalFrac, st)};
  }
  // a w rounded (ties up): the high word of a w 2^32 plus bit 31 of its low word. |a w| <
  // 2^30, so it can neither saturate nor overflow.
  static constexpr Signal weigh(Signal a, Weight w) {
    return {fx::round_high_word(fx::widening_product(a.raw, w.raw))};
  }
  static constexpr Signal mul(Signal a, Signal b, fx::Status& st) {
    return {fx::mul_dyn(a.raw, b.raw, kSignalFrac, kSignalFrac, kSignalFrac, st)};
  }
  // a / b for b > 0 (callers guarantee it), rounded to nearest, saturated.
  static constexpr Signal div_positive(Signal a, Signal b, fx::Status& st) {
    if (b.raw <= 0) {
      st.saturated = true;
      return {a.raw < 0 ? fx::kMin : fx::kMax};
    }
    const std::int64_t n = static_cast<std::int64_t>(a.raw) * (std::int64_t{1} << kSignalFrac);
    const std::int64_t half = b.raw / 2;
    const std::int64_t q = n >= 0 ? (n + half) / b.raw : -((-n + half) / b.raw);
    return {fx::saturate(q, st)};
  }
  static constexpr bool less(Signal a, Signal b) { return a.raw < b.raw; }
  static constexpr int sign(Signal a) { return (a.raw > 0) - (a.raw < 0); }
  // A constant as a signal, from a coefficient (used for +-C of the LWR friction term).
  static constexpr Signal from_coef(Coef c, fx::Status& st) { return {fx::rescale_dyn(c.raw, c.frac, kSignalFrac, st)}; }
  // (a - b) * c for two angles: the difference is exact (Q28), then scaled once. A
  // difference beyond int32 (a step of 8 rad or more in one cycle) saturates, toward a's
  // sign (an overflowing difference has operands of opposite signs).
  static constexpr Signal angle_difference_scaled(Angle a, Angle b, Coef c, fx::Status& st) {
    std::int32_t d = 0;
    if (__builtin_sub_overflow(a, b, &d)) [[unlikely]] {
      st.saturated = true;
      return {a < 0 ? fx::kMin : fx::kMax};
    }
    return {fx::mul_dyn(d, c.raw, kAngleFrac, c.frac, kSignalFrac, st)};
  }
  // The angle as a signal (rad in Q20), for comparisons with limits.
  static constexpr Signal angle_as_signal(Angle a, fx::Status& st) { return {fx::rescale_dyn(a, kAngleFrac, kSignalFrac, st)}; }
  static constexpr bool angle_less(Angle a, Angle b) { return a < b; }

  // Table indexing: floor and fraction of x >= 0, nearest integer of any x.
  static constexpr int floor_index(Signal x) { return x.raw >> kSignalFrac; }
  static constexpr Signal fraction(Signal x) { return {x.raw & ((std::int32_t{1} << kSignalFrac) - 1)}; }
  // floor(x + 1/2) = floor((floor(2 x) + 1) / 2): two shifts in int32, no int64 sum.
  static constexpr int round_index(Signal x) { return ((x.raw >> (kSignalFrac - 1)) + 1) >> 1; }
  static constexpr Signal unit(int sign) { return {sign * (std::int32_t{1} << kSignalFrac)}; }
  // A small integer (|i| < 2048) as a signal, without floating point.
  static constexpr Signal from_int(int i) { return {static_cast<std::int32_t>(i) * (std::int32_t{1} << kSignalFrac)}; }
};

struct DoubleArith {
  static constexpr bool kIsFixed = false;
  using Signal = double;
  using Coef = double;
  using Angle = double;
  using Weight = double;

  static constexpr Signal signal(double v) { return v; }
  static constexpr Angle angle(double v) { return v; }
  static constexpr Coef coef(double v) { return v; }
  static constexpr Weight weight(double w) { return w; }
  static constexpr Signal zero() { return 0.0; }
  static constexpr Coef coef_half() { return 0.5; }
  static constexpr Signal add(Signal a, Signal b, fx::Status&) { return a + b; }
  static constexpr Signal sub(Signal a, Signal b, fx::Status&) { return a - b; }
  static constexpr Signal neg(Signal a, fx::Status&) { return -a; }
  static constexpr Signal abs(Signal a, fx::Status&) { return a < 0 ? -a : a; }
  static constexpr Signal scale(Signal a, Coef c, fx::Status&) { return a * c; }
  static constexpr Signal mul(Signal a, Signal b, fx::Status&) { return a * b; }
  static constexpr Signal weigh(Signal a, Weight w) { return a * w; }
  static constexpr Signal div_positive(Signal a, Signal b, fx::Status& st) {
    if (!(b > 0)) {
      st.saturated = true;
      return a < 0 ? -1e300 : 1e300;
    }
    return a / b;
  }
  static constexpr bool less(Signal a, Signal b) { return a < b; }
  static constexpr int sign(Signal a) { return (a > 0) - (a < 0); }
  static constexpr Signal from_coef(Coef c, fx::Status&) { return c; }
  static constexpr Signal angle_difference_scaled(Angle a, Angle b, Coef c, fx::Status&) { return (a - b) * c; }
  static constexpr Signal angle_as_signal(Angle a, fx::Status&) { return a; }
  static constexpr bool angle_less(Angle a, Angle b) { return a < b; }

  static constexpr int floor_index(Signal x) {
    const int i = static_cast<int>(x);
    return x < i ? i - 1 : i;
  }
  static constexpr Signal fraction(Signal x) { return x - floor_index(x); }
  static constexpr int round_index(Signal x) { return floor_index(x + 0.5); }
  static constexpr Signal unit(int sign) { return sign; }
  static constexpr Signal from_int(int i) { return i; }
};

}  // namespace tauguard::detector
