// Fixed-point arithmetic of the tauguard firmware: Q formats on int32 with int64
// intermediates, round-to-nearest (ties toward +infinity) and saturation on every store,
// recorded in a sticky flag. The generated model code alone truncates instead (floor) and
// does not saturate, within the generator's proof (fx::proven::, the *_floor_dyn forms).
// Integer-only: this header must compile with -mgeneral-regs-only (tests/firmware builds it
// that way).
//
// A value x in format F (F fractional bits) is stored as raw = round(x * 2^F), so Q<30>
// holds [-2, 2) with resolution 2^-30 and Q<28> holds [-8, 8). F may be negative for
// large values or larger than 31 for tiny ones. Formats are in the type (Q<F>) or, in
// generated code, in the template arguments of every operation.
#pragma once

#include <cstdint>
#include <type_traits>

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

// Clamps to int32, raising the flag when it clamps. v fits when it equals its low word
// sign-extended: on a 32-bit core one comparison of the high word with the low word's sign
// and a branch that is taken only when it clamps (generated code, which has thousands of
// stores in one function, does not saturate: fx::proven:: below).
constexpr std::int32_t saturate(std::int64_t v, Status& st) {
  const auto lo = static_cast<std::int32_t>(v);
  if (static_cast<std::int64_t>(lo) == v) return lo;
  st.saturated = true;
  return v < 0 ? kMin : kMax;
}

// v * 2^n for 0 <= n < 63, clamped to the int64 range (a clamped value then saturates
// any int32 store, so an overflow is never silent).
constexpr std::int64_t shift_left_clamped(std::int64_t v, int n) {
  if (n == 0) return v;
  if (v > (INT64_MAX >> n)) return INT64_MAX;
  if (v < (INT64_MIN >> n)) return INT64_MIN;
  return v * (std::int64_t{1} << n);
}

// v / 2^n rounded to nearest, ties toward +infinity: floor(v / 2^n + 1/2). n <= 0
// multiplies by 2^-n, clamped.
//
// Why ties go up and not away from zero (docs/fixed-point.md, "Rounding"): it is the rounding
// of ARM's own rounding instructions (SMMULR, SQRDMULH) and of CMSIS-DSP's rounded shifts, it
// has the same error bound (half a unit), and it is floor((v + 2^(n-1)) / 2^n) whatever the
// sign: no sign correction, and a sum whose coarse operand is a multiple of 2^n rounds as its
// fine operand alone (fx::proven::add), which halves the instructions of generated code on a
// Cortex-M4. The price: -x rounds to -(x rounded) except at an exact tie, where the two differ
// by one unit.
constexpr std::int64_t round_shift(std::int64_t v, int n) {
  if (n <= 0) return shift_left_clamped(v, -n);
  if (n >= 64) return 0;  // -1/2 <= v / 2^n < 1/2: rounds to zero
  // floor(v / 2^n) plus the first bit shifted out: no addition, so no overflow at INT64_MAX.
  return (v >> n) + ((v >> (n - 1)) & 1);
}

// round_shift for |v| <= 2^62 and 1 <= n <= 62, without branches (arithmetic shift).
constexpr std::int64_t round_shift_small(std::int64_t v, int n) {
  const std::int64_t half = std::int64_t{1} << (n - 1);
  return (v + half) >> n;
}

// The operations with their formats as arguments. The templates below call these with
// constant formats (so the compiler folds every shift); the generator's plan interpreter
// (codegen/fixed/fixed_eval.*) calls them directly, so both compute bit for bit the same.

// a / 2^n rounded (ties up) for an int32 and 1 <= n <= 31, in 32-bit arithmetic: floor(a /
// 2^n) plus the first bit shifted out (no addition that could overflow); it always fits.
// With a constant n (fx::proven::) it is two shifts and an add.
constexpr std::int32_t round_shift_int32(std::int32_t a, int n) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a >> n) + (static_cast<std::uint32_t>(a >> (n - 1)) & 1u));
}

// raw value in format from, in format to (rounded, saturated); to - from < 32. In 32-bit
// arithmetic (the formats may be run-time values, and a 64-bit shift by a run-time amount
// is long on a 32-bit core): a finer format shifts left and fits when shifting back gives
// a again; a coarser one is round_shift of an int32, which always fits, and is 0 from a
// shift of 32 on (|a| / 2^32 <= 1/2, and ties go up).
constexpr std::int32_t rescale_dyn(std::int32_t a, int from, int to, Status& st) {
  if (to >= from) {
    const int k = to - from;
    const auto shifted = static_cast<std::int32_t>(static_cast<std::uint32_t>(a) << k);
    if ((shifted >> k) == a) return shifted;
    st.saturated = true;
    return a < 0 ? kMin : kMax;
  }
  const int n = from - to;
  return n >= 32 ? 0 : round_shift_int32(a, n);
}

// a * b in int64, as one 32 x 32 -> 64-bit multiply (SMULL on a Cortex-M). An operand that
// is the result of a saturating sum is a choice between the sum and a clamp value; GCC 12
// widens that choice to int64 before the product and then multiplies 64 x 64 bits (five
// instructions more, measured on the M4 in the lags and observers). The empty asm keeps
// each operand a 32-bit register value at this point, so the product is a widening one. It
// emits no instruction, and the product is the same exact value either way.
constexpr std::int64_t widening_product(std::int32_t a, std::int32_t b) {
  if (!std::is_constant_evaluated()) asm("" : "+r"(a), "+r"(b));
  return static_cast<std::int64_t>(a) * b;
}

// p / 2^32 rounded (ties up) for |p| <= 2^62: the high word plus bit 31 of the low word, in
// 32-bit arithmetic (an ADD with a shifted operand on a Cortex-M); it always fits.
constexpr std::int32_t round_high_word(std::int64_t p) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(p >> 32) + (static_cast<std::uint32_t>(p) >> 31));
}

// a (format fa) * b (format fb) in format fo, rounded and saturated, for any shift =
// fa + fb - fo > -32, in 32-bit shifts only (a 64-bit shift by a run-time amount is long
// on a 32-bit core): floor(p / 2^shift) plus the first bit shifted out, which is
// round_shift. mul_dyn below takes it when its short forms do not apply.
[[gnu::noinline]] constexpr std::int32_t mul_dyn_exact(std::int32_t a, std::int32_t b, int fa, int fb, int fo, Status& st) {
  const std::int64_t p = widening_product(a, b);  // format fa + fb, exact, |p| <= 2^62
  const int shift = fa + fb - fo;
  // The detector's products shift by a coefficient's run-time format, and a 64-bit shift by
  // a run-time amount is long on a 32-bit core; the three forms below use 32-bit shifts only
  // and compute floor(p / 2^shift) plus the first bit shifted out, which is round_shift.
  if (shift > 32 && shift <= 62) {
    // |p| / 2^shift <= 2^29: it always fits. floor(p / 2^shift) is the high word shifted by
    // k = shift - 32, and the first bit shifted out (bit shift-1 of p) is bit k-1 of it.
    return round_shift_int32(static_cast<std::int32_t>(p >> 32), shift - 32);
  }
  if (shift == 31 || shift == 32) {
    // A coefficient in [1/4, 1) in magnitude times a Q20 signal (Q31 or Q32: the time-variant
    // band's C, the contact level's halves): |p| <= 2^62, so the result fits except p = 2^62
    // exactly (both operands INT32_MIN) at shift 31, the one case whose high word reaches 2^30.
    const auto lo = static_cast<std::uint32_t>(p);
    const auto hi = static_cast<std::int32_t>(p >> 32);
    if (shift == 32) return round_high_word(p);
    if (hi >= (std::int32_t{1} << 30)) [[unlikely]] {
      st.saturated = true;
      return kMax;
    }
    return static_cast<std::int32_t>(((static_cast<std::uint32_t>(hi) << 1) | (lo >> 31)) + ((lo >> 30) & 1u));
  }
  if (shift >= 1 && shift <= 30) {
    // floor(p / 2^shift) as high and low words, plus bit shift-1 of p, saturated: it fits
    // when the high word is the low word's sign, and adding the bit overflows only at
    // INT32_MAX (ADDS, BVS).
    const auto lo = static_cast<std::uint32_t>(p);
    const auto hi = static_cast<std::int32_t>(p >> 32);
    const std::uint32_t bit = (lo >> (shift - 1)) & 1u;
    const auto low = static_cast<std::int32_t>((lo >> shift) | (static_cast<std::uint32_t>(hi) << (32 - shift)));
    std::int32_t r = 0;
    if ((hi >> shift) != (low >> 31) || __builtin_add_overflow(low, static_cast<std::int32_t>(bit), &r)) [[unlikely]] {
      st.saturated = true;
      return hi < 0 ? kMin : kMax;
    }
    return r;
  }
  return saturate(round_shift(p, shift), st);
}

// a (format fa) * b (format fb) in format fo; fa + fb - fo > -32. The same value as
// mul_dyn_exact, bit for bit; the detector's products shift by a coefficient's run-time
// format, and two short forms cover nearly all of them:
//   shift 33..62 (a coefficient below 1/4 in magnitude times a Q20 signal): the result is
//     in the high word; with t = floor(p / 2^(shift-1)), round(p / 2^shift) (ties up) is
//     floor((t + 1) / 2), and |t| <= 2^30, so t + 1 cannot overflow.
//   shift 1..32: a is shifted left by m = 32 - shift first, when that is exact (the test
//     shifts back); then p = a b 2^m and the result is its high word plus bit 31 of its
//     low word (|p| <= 2^62: no overflow). Only |a| >= 2^(shift-1) fails the test (an
//     angle step of 1 rad in one cycle for the velocity difference): those, and every
//     other shift, take mul_dyn_exact.
constexpr std::int32_t mul_dyn(std::int32_t a, std::int32_t b, int fa, int fb, int fo, Status& st) {
  const int shift = fa + fb - fo;
  if (shift > 32 && shift <= 62) {
    const auto hi = static_cast<std::int32_t>(widening_product(a, b) >> 32);
    return ((hi >> (shift - 33)) + 1) >> 1;
  }
  if (shift >= 1 && shift <= 32) {
    const int m = 32 - shift;
    const auto scaled = static_cast<std::int32_t>(static_cast<std::uint32_t>(a) << m);
    if ((scaled >> m) == a) [[likely]] {
      return round_high_word(widening_product(scaled, b));
    }
  }
  return mul_dyn_exact(a, b, fa, fb, fo, st);
}

// a (format fa) +- b (format fb), both aligned exactly in int64 at the finer of their
// formats (at most 30 bits apart, so |sum| <= 2^62): the sum, in format `frac`.
struct AlignedSum {
  std::int64_t sum;
  int frac;
};
constexpr AlignedSum aligned_sum(std::int32_t a, std::int32_t b, int fa, int fb, bool subtract) {
  const int f = fa > fb ? fa : fb;
  const std::int64_t x = static_cast<std::int64_t>(a) * (std::int64_t{1} << (f - fa));
  const std::int64_t y = static_cast<std::int64_t>(b) * (std::int64_t{1} << (f - fb));
  return {subtract ? x - y : x + y, f};
}

// -a and |a| in int64, saturated into int32: -INT32_MIN and |INT32_MIN| = 2^31 clamp to
// INT32_MAX and raise the flag. |a| has no branch: m is 0 for a >= 0 and -1 for a < 0
// (arithmetic shift), so (a ^ m) - m is a or -a.
constexpr std::int32_t neg_saturated(std::int32_t a, Status& st) { return saturate(-static_cast<std::int64_t>(a), st); }
constexpr std::int32_t abs_saturated(std::int32_t a, Status& st) {
  const std::int64_t v = a;
  const std::int64_t m = v >> 63;
  return saturate((v ^ m) - m, st);
}

// a +- b in format fo, rounded once.
constexpr std::int32_t add_dyn(std::int32_t a, std::int32_t b, int fa, int fb, int fo, bool subtract, Status& st) {
  const auto [s, f] = aligned_sum(a, b, fa, fb, subtract);
  if (fo >= f) return saturate(shift_left_clamped(s, fo - f), st);
  if (f - fo <= 62) return saturate(round_shift_small(s, f - fo), st);
  return saturate(round_shift(s, f - fo), st);
}

// -a and |a| in format fo.
constexpr std::int32_t neg_dyn(std::int32_t a, int fa, int fo, Status& st) {
  return rescale_dyn(neg_saturated(a, st), fa, fo, st);
}
constexpr std::int32_t abs_dyn(std::int32_t a, int fa, int fo, Status& st) {
  return rescale_dyn(abs_saturated(a, st), fa, fo, st);
}

// Truncating forms: the arithmetic of the generated model code (fx::proven:: below), which
// stores floor(v / 2^n) instead of rounding (docs/fixed-point.md, "Rounding"). A truncated
// store is off by less than one unit, always downwards, where a rounded one is off by at
// most half a unit; the plan's error bounds count one unit per store. What it buys: on a
// Cortex-M4 a product is SMULL and two merged shifts (3 instructions, 5 rounded), and with
// n = 32 the high word alone. These are the saturating int64 forms, which the generator's
// plan interpreter (codegen/fixed/fixed_eval.*) runs and tests compare fx::proven:: with.

// v / 2^n rounded toward -infinity (arithmetic shift); n <= 0 multiplies by 2^-n, clamped.
constexpr std::int64_t floor_shift(std::int64_t v, int n) {
  if (n <= 0) return shift_left_clamped(v, -n);
  return v >> (n > 63 ? 63 : n);  // from 63 on: -1 or 0
}

constexpr std::int32_t rescale_floor_dyn(std::int32_t a, int from, int to, Status& st) {
  if (to >= from) return rescale_dyn(a, from, to, st);  // exact: the same as rounded
  const int n = from - to;
  return n >= 32 ? (a < 0 ? -1 : 0) : a >> n;
}

constexpr std::int32_t mul_floor_dyn(std::int32_t a, std::int32_t b, int fa, int fb, int fo, Status& st) {
  return saturate(floor_shift(static_cast<std::int64_t>(a) * b, fa + fb - fo), st);
}

constexpr std::int32_t add_floor_dyn(std::int32_t a, std::int32_t b, int fa, int fb, int fo, bool subtract, Status& st) {
  const auto [s, f] = aligned_sum(a, b, fa, fb, subtract);
  return saturate(floor_shift(s, f - fo), st);
}

constexpr std::int32_t neg_floor_dyn(std::int32_t a, int fa, int fo, Status& st) {
  return rescale_floor_dyn(neg_saturated(a, st), fa, fo, st);
}

constexpr std::int32_t abs_floor_dyn(std::int32_t a, int fa, int fo, Status& st) {
  return rescale_floor_dyn(abs_saturated(a, st), fa, fo, st);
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
// ranges. For such a value the saturating store can never clamp, so these skip it: the
// truncating forms above (*_floor_dyn), bit for bit, without the clamp and the flag. They
// are not for hand-written code, where no proof exists: there a value out of range would
// wrap instead of saturating. tests/codegen checks the proof on sampled inputs (the plan
// interpreter, which saturates, never raises its flag) and that generated code and
// interpreter agree bit for bit.
namespace proven {

// Every function here relies on the plan's proof: each operand is a proven value, so |raw| <
// 2^31 (never INT32_MIN), and the exact result, truncated once, fits int32. Under that
// premise the forms below compute bit for bit what the *_floor_dyn functions above compute,
// mostly in 32-bit registers: int32 arithmetic modulo 2^32 gives the exact result when the
// exact result fits. tests/firmware/test_fixed_point.cpp checks every form against them.

// The int64 result, known to fit int32, as int32.
constexpr std::int32_t narrow(std::int64_t v) { return static_cast<std::int32_t>(v); }

// floor(v / 2^N) for any N; N <= 0 is an exact multiply (the caller knows it fits).
template <int N>
constexpr std::int64_t floor_shift_any(std::int64_t v) {
  if constexpr (N <= 0) {
    return v * (std::int64_t{1} << -N);
  } else {
    return v >> (N > 63 ? 63 : N);
  }
}

// floor(a / 2^N) of an int32, 1 <= N <= 31: one arithmetic shift.
template <int N>
constexpr std::int32_t floor_shift32(std::int32_t a) {
  static_assert(N >= 1 && N <= 31, "floor_shift32: shift out of range");
  return a >> N;
}

// a * 2^K modulo 2^32 (the caller knows the result fits), 0 <= K <= 31.
template <int K>
constexpr std::uint32_t shift_left32(std::int32_t a) {
  static_assert(K >= 0 && K <= 31, "shift_left32: shift out of range");
  return static_cast<std::uint32_t>(a) << K;
}

// a in format From, in format To (truncated when coarser).
template <int To, int From>
constexpr std::int32_t rescale_raw(std::int32_t a) {
  constexpr int n = From - To;
  if constexpr (n <= 0 && n > -32) {
    return static_cast<std::int32_t>(shift_left32<-n>(a));
  } else if constexpr (n >= 1 && n <= 31) {
    return floor_shift32<n>(a);
  } else {
    return narrow(floor_shift_any<n>(a));
  }
}

template <int To, int From>
constexpr std::int32_t rescale(std::int32_t a) {
  static_assert(To - From < 32 && From - To < 64, "rescale: shift too large");
  return rescale_raw<To, From>(a);
}

// The product is exact in int64; for 1 <= n <= 32 the low 32 bits of floor(p / 2^n) are what
// is kept (on a Cortex-M4: SMULL and two shifts merged into one ORR; for n = 32 the high
// word, SMULL alone).
template <int Fo, int Fa, int Fb>
constexpr std::int32_t mul(std::int32_t a, std::int32_t b) {
  static_assert(Fa + Fb - Fo > -32, "mul: output format too fine for the operands");
  constexpr int n = Fa + Fb - Fo;
  const std::int64_t p = static_cast<std::int64_t>(a) * b;
  if constexpr (n >= 1 && n <= 32) {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(p) >> n));
  } else {
    return narrow(floor_shift_any<n>(p));
  }
}

// a +- b in format Fo, equal to aligning both at the finer format f in int64 and truncating
// once by n = f - Fo. When the coarser operand's alignment is at least n, it is a multiple
// of 2^n and passes the truncation unchanged: the result is the finer operand shifted by n
// plus the coarser one shifted (two instructions instead of about eight). For n = 1 and one
// format: floor((a + b) / 2) = (a >> 1) + (b >> 1) + (a & b & 1), and with - b the last term
// is -(~a & b & 1).
template <int Fo, int Fa, int Fb, bool Subtract>
constexpr std::int32_t add_or_sub(std::int32_t a, std::int32_t b) {
  static_assert(Fa - Fb <= 30 && Fb - Fa <= 30, "add: operand formats too far apart");
  constexpr int f = Fa > Fb ? Fa : Fb;
  static_assert(Fo - f < 32, "add: output format too fine");
  constexpr int n = f - Fo;
  if constexpr (n >= 1 && n <= 31 && Fa - Fb >= n) {
    const auto ra = static_cast<std::uint32_t>(floor_shift32<n>(a));
    const std::uint32_t bb = shift_left32<Fa - Fb - n>(b);
    return static_cast<std::int32_t>(Subtract ? ra - bb : ra + bb);
  } else if constexpr (n >= 1 && n <= 31 && Fb - Fa >= n) {
    // -b exists in int32 (b is never INT32_MIN); formed modulo 2^32 to stay defined.
    const auto sb = Subtract ? static_cast<std::int32_t>(0u - static_cast<std::uint32_t>(b)) : b;
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(floor_shift32<n>(sb)) + shift_left32<Fb - Fa - n>(a));
  } else if constexpr (n == 1 && Fa == Fb) {
    const auto ha = static_cast<std::uint32_t>(a >> 1);
    const auto hb = static_cast<std::uint32_t>(b >> 1);
    if constexpr (Subtract) {
      return static_cast<std::int32_t>(ha - hb - (static_cast<std::uint32_t>(~a & b) & 1u));
    } else {
      return static_cast<std::int32_t>(ha + hb + (static_cast<std::uint32_t>(a & b) & 1u));
    }
  } else {
    const std::int64_t x = static_cast<std::int64_t>(a) * (std::int64_t{1} << (f - Fa));
    const std::int64_t y = static_cast<std::int64_t>(b) * (std::int64_t{1} << (f - Fb));
    return narrow(floor_shift_any<n>(Subtract ? x - y : x + y));
  }
}

template <int Fo, int Fa, int Fb>
constexpr std::int32_t add(std::int32_t a, std::int32_t b) {
  return add_or_sub<Fo, Fa, Fb, false>(a, b);
}

template <int Fo, int Fa, int Fb>
constexpr std::int32_t sub(std::int32_t a, std::int32_t b) {
  return add_or_sub<Fo, Fa, Fb, true>(a, b);
}

// -a and |a| in format Fo: a is never INT32_MIN, so -a exists in int32 (formed modulo 2^32
// to stay defined).
template <int Fo, int Fa>
constexpr std::int32_t neg(std::int32_t a) {
  static_assert(Fo - Fa < 32 && Fa - Fo < 64, "neg: format change too large");
  return rescale_raw<Fo, Fa>(static_cast<std::int32_t>(0u - static_cast<std::uint32_t>(a)));
}

template <int Fo, int Fa>
constexpr std::int32_t abs(std::int32_t a) {
  static_assert(Fo - Fa < 32 && Fa - Fo < 64, "abs: format change too large");
  const auto u = static_cast<std::uint32_t>(a);
  return rescale_raw<Fo, Fa>(static_cast<std::int32_t>(a < 0 ? 0u - u : u));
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
