// Fixed-point arithmetic of the tauguard firmware: Q formats on int32 with int64
// intermediates, round-to-nearest (halves away from zero) and saturation on every store,
// recorded in a sticky flag. Integer-only: this header must compile with
// -mgeneral-regs-only (tests/firmware builds it that way).
//
// A value x in format F (F fractional bits) is stored as raw = round(x * 2^F), so Q<30>
// holds [-2, 2) with resolution 2^-30 and Q<28> holds [-8, 8). F may be negative for
// large values or larger than 31 for tiny ones. Formats are in the type (Q<F>) or, in
// generated code, in the template arguments of every operation.
#pragma once

#include <cstdint>

namespace tauguard::fx {

// Sticky saturation flag: set by any store that had to clamp, never cleared here.
struct Status {
  bool saturated = false;
};

template <int F>
struct Q {
  static constexpr int frac = F;
  std::int32_t raw = 0;
};

inline constexpr std::int32_t kMax = INT32_MAX;
inline constexpr std::int32_t kMin = INT32_MIN;

// Clamps to int32, raising the flag when it clamps. Written without branches (the
// compiler makes conditional moves of it), because generated code has thousands of these
// in one straight-line function.
constexpr std::int32_t saturate(std::int64_t v, Status& st) {
  const std::int64_t c = v < kMin ? std::int64_t{kMin} : (v > kMax ? std::int64_t{kMax} : v);
  st.saturated = st.saturated | (c != v);
  return static_cast<std::int32_t>(c);
}

// v * 2^n for 0 <= n < 63, clamped to the int64 range (a clamped value then saturates
// any int32 store, so an overflow is never silent).
constexpr std::int64_t shift_left_clamped(std::int64_t v, int n) {
  if (n == 0) return v;
  if (v > (INT64_MAX >> n)) return INT64_MAX;
  if (v < (INT64_MIN >> n)) return INT64_MIN;
  return v * (std::int64_t{1} << n);
}

// v / 2^n rounded to nearest, halves away from zero (symmetric about zero, so that
// -x rounds to -(x rounded)). n <= 0 multiplies by 2^-n, clamped.
constexpr std::int64_t round_shift(std::int64_t v, int n) {
  if (n <= 0) return shift_left_clamped(v, -n);
  if (n >= 64) return 0;  // |v| < 2^63 <= 2^(n-1): rounds to zero
  const std::uint64_t half = std::uint64_t{1} << (n - 1);
  if (v >= 0) return static_cast<std::int64_t>((static_cast<std::uint64_t>(v) + half) >> n);
  // Negate in unsigned arithmetic so that INT64_MIN is handled too.
  const std::uint64_t m = (~static_cast<std::uint64_t>(v) + 1u + half) >> n;
  return -static_cast<std::int64_t>(m);
}

// round_shift for |v| <= 2^62 and 1 <= n <= 62, without branches: floor((v + h - [v < 0])
// / 2^n) with h = 2^(n-1) is v / 2^n rounded half away from zero (arithmetic shift).
constexpr std::int64_t round_shift_small(std::int64_t v, int n) {
  const std::int64_t half = std::int64_t{1} << (n - 1);
  return (v + half - static_cast<std::int64_t>(v < 0)) >> n;
}

// The operations with their formats as arguments. The templates below call these with
// constant formats (so the compiler folds every shift); the generator's plan interpreter
// (codegen/fixed/fixed_eval.*) calls them directly, so both compute bit for bit the same.

// raw value in format from, in format to (rounded, saturated); |to - from| < 32.
constexpr std::int32_t rescale_dyn(std::int32_t a, int from, int to, Status& st) {
  if (to >= from) return saturate(static_cast<std::int64_t>(a) * (std::int64_t{1} << (to - from)), st);
  return saturate(round_shift(a, from - to), st);
}

// a (format fa) * b (format fb) in format fo; fa + fb - fo > -32.
constexpr std::int32_t mul_dyn(std::int32_t a, std::int32_t b, int fa, int fb, int fo, Status& st) {
  const std::int64_t p = static_cast<std::int64_t>(a) * b;  // format fa + fb, exact, |p| <= 2^62
  const int shift = fa + fb - fo;
  if (shift >= 1 && shift <= 62) return saturate(round_shift_small(p, shift), st);
  return saturate(round_shift(p, shift), st);
}

// a (format fa) +- b (format fb) in format fo: both aligned exactly in int64 at the finer of
// their formats (at most 30 bits apart, so |sum| <= 2^62), then rounded once.
constexpr std::int32_t add_dyn(std::int32_t a, std::int32_t b, int fa, int fb, int fo, bool subtract, Status& st) {
  const int f = fa > fb ? fa : fb;
  const std::int64_t x = static_cast<std::int64_t>(a) * (std::int64_t{1} << (f - fa));
  const std::int64_t y = static_cast<std::int64_t>(b) * (std::int64_t{1} << (f - fb));
  const std::int64_t s = subtract ? x - y : x + y;
  if (fo >= f) return saturate(shift_left_clamped(s, fo - f), st);
  if (f - fo <= 62) return saturate(round_shift_small(s, f - fo), st);
  return saturate(round_shift(s, f - fo), st);
}

// -a in format fo (-INT32_MIN saturates).
constexpr std::int32_t neg_dyn(std::int32_t a, int fa, int fo, Status& st) {
  return rescale_dyn(saturate(-static_cast<std::int64_t>(a), st), fa, fo, st);
}

// |a| in format fo. Branch-free: m is 0 for a >= 0 and -1 for a < 0 (arithmetic shift), so
// (a ^ m) - m is a or -a, formed in int64 so that |INT32_MIN| = 2^31 exists and then
// saturates to INT32_MAX, raising the flag.
constexpr std::int32_t abs_dyn(std::int32_t a, int fa, int fo, Status& st) {
  const std::int64_t v = a;
  const std::int64_t m = v >> 63;
  return rescale_dyn(saturate((v ^ m) - m, st), fa, fo, st);
}

template <int To, int From>
constexpr std::int32_t rescale(std::int32_t a, Status& st) {
  static_assert(To - From < 32 && From - To < 64, "rescale: shift too large");
  return rescale_dyn(a, From, To, st);
}

template <int Fo, int Fa, int Fb>
constexpr std::int32_t mul(std::int32_t a, std::int32_t b, Status& st) {
  static_assert(Fa + Fb - Fo > -32, "mul: output format too fine for the operands");
  return mul_dyn(a, b, Fa, Fb, Fo, st);
}

template <int Fo, int Fa, int Fb>
constexpr std::int32_t add(std::int32_t a, std::int32_t b, Status& st) {
  static_assert(Fa - Fb <= 30 && Fb - Fa <= 30, "add: operand formats too far apart");
  static_assert(Fo - (Fa > Fb ? Fa : Fb) < 32, "add: output format too fine");
  return add_dyn(a, b, Fa, Fb, Fo, false, st);
}

template <int Fo, int Fa, int Fb>
constexpr std::int32_t sub(std::int32_t a, std::int32_t b, Status& st) {
  static_assert(Fa - Fb <= 30 && Fb - Fa <= 30, "sub: operand formats too far apart");
  static_assert(Fo - (Fa > Fb ? Fa : Fb) < 32, "sub: output format too fine");
  return add_dyn(a, b, Fa, Fb, Fo, true, st);
}

template <int Fo, int Fa>
constexpr std::int32_t neg(std::int32_t a, Status& st) {
  return neg_dyn(a, Fa, Fo, st);
}

template <int Fo, int Fa>
constexpr std::int32_t abs(std::int32_t a, Status& st) {
  static_assert(Fo - Fa < 32 && Fa - Fo < 64, "abs: format change too large");
  return abs_dyn(a, Fa, Fo, st);
}

// An input clamped to its declared raw range [lo, hi]; outside it the flag is raised, so an
// out-of-range state is never computed with silently (and never wraps).
constexpr std::int32_t clamp_input(std::int32_t v, std::int32_t lo, std::int32_t hi, Status& st) {
  if (v < lo) {
    st.saturated = true;
    return lo;
  }
  if (v > hi) {
    st.saturated = true;
    return hi;
  }
  return v;
}

// Operations on values whose range is proven, for generated code only.
//
// The generator's plan (codegen/fixed/fixed_plan.hpp) gives every computed value a format
// in which its proven magnitude R plus its proven error e stays below 2^31 raw units (R
// takes at most half of int32 and e < R), once the inputs are clamped to their declared
// ranges. For such a value the saturating store above can never clamp, so these skip it:
// the same rounding, bit for bit, without the clamp and the flag (half the instructions
// of a generated function). They are not for hand-written code, where no proof exists:
// there a value out of range would wrap instead of saturating. tests/codegen checks the
// proof on sampled inputs (the plan interpreter, which saturates, never raises its flag)
// and that generated code and interpreter agree bit for bit.
namespace proven {

// The int64 result, known to fit int32, as int32.
constexpr std::int32_t narrow(std::int64_t v) { return static_cast<std::int32_t>(v); }

// v / 2^n rounded half away from zero for any n (n <= 0: exact multiply, known to fit).
constexpr std::int64_t round_shift_any(std::int64_t v, int n) {
  if (n <= 0) return v * (std::int64_t{1} << -n);
  if (n <= 62) return round_shift_small(v, n);
  return round_shift(v, n);
}

template <int To, int From>
constexpr std::int32_t rescale(std::int32_t a) {
  static_assert(To - From < 32 && From - To < 64, "rescale: shift too large");
  return narrow(round_shift_any(a, From - To));
}

template <int Fo, int Fa, int Fb>
constexpr std::int32_t mul(std::int32_t a, std::int32_t b) {
  static_assert(Fa + Fb - Fo > -32, "mul: output format too fine for the operands");
  return narrow(round_shift_any(static_cast<std::int64_t>(a) * b, Fa + Fb - Fo));
}

template <int Fo, int Fa, int Fb, bool Subtract>
constexpr std::int32_t add_or_sub(std::int32_t a, std::int32_t b) {
  static_assert(Fa - Fb <= 30 && Fb - Fa <= 30, "add: operand formats too far apart");
  constexpr int f = Fa > Fb ? Fa : Fb;
  static_assert(Fo - f < 32, "add: output format too fine");
  const std::int64_t x = static_cast<std::int64_t>(a) * (std::int64_t{1} << (f - Fa));
  const std::int64_t y = static_cast<std::int64_t>(b) * (std::int64_t{1} << (f - Fb));
  return narrow(round_shift_any(Subtract ? x - y : x + y, f - Fo));
}

template <int Fo, int Fa, int Fb>
constexpr std::int32_t add(std::int32_t a, std::int32_t b) {
  return add_or_sub<Fo, Fa, Fb, false>(a, b);
}

template <int Fo, int Fa, int Fb>
constexpr std::int32_t sub(std::int32_t a, std::int32_t b) {
  return add_or_sub<Fo, Fa, Fb, true>(a, b);
}

// -a and |a| in format Fo: formed in int64, so -INT32_MIN exists before the rescale.
template <int Fo, int Fa>
constexpr std::int32_t neg(std::int32_t a) {
  static_assert(Fo - Fa < 32 && Fa - Fo < 64, "neg: format change too large");
  return narrow(round_shift_any(-static_cast<std::int64_t>(a), Fa - Fo));
}

template <int Fo, int Fa>
constexpr std::int32_t abs(std::int32_t a) {
  static_assert(Fo - Fa < 32 && Fa - Fo < 64, "abs: format change too large");
  const std::int64_t v = a;
  const std::int64_t m = v >> 63;
  return narrow(round_shift_any((v ^ m) - m, Fa - Fo));
}

}  // namespace proven

// Typed wrappers for hand-written firmware code.
template <int Fo, int Fa, int Fb>
constexpr Q<Fo> operator_mul(Q<Fa> a, Q<Fb> b, Status& st) {
  return {mul<Fo, Fa, Fb>(a.raw, b.raw, st)};
}
template <int Fo, int Fa, int Fb>
constexpr Q<Fo> operator_add(Q<Fa> a, Q<Fb> b, Status& st) {
  return {add<Fo, Fa, Fb>(a.raw, b.raw, st)};
}
template <int Fo, int Fa, int Fb>
constexpr Q<Fo> operator_sub(Q<Fa> a, Q<Fb> b, Status& st) {
  return {sub<Fo, Fa, Fb>(a.raw, b.raw, st)};
}
template <int Fo, int Fa>
constexpr Q<Fo> convert(Q<Fa> a, Status& st) {
  return {rescale<Fo, Fa>(a.raw, st)};
}
template <int Fo, int Fa>
constexpr Q<Fo> operator_abs(Q<Fa> a, Status& st) {
  return {abs<Fo, Fa>(a.raw, st)};
}

}  // namespace tauguard::fx
