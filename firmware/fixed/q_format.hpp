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

// raw value in format From, in format To (rounded, saturated).
template <int To, int From>
constexpr std::int32_t rescale(std::int32_t a, Status& st) {
  if constexpr (To >= From) {
    static_assert(To - From < 32, "rescale: shift too large");
    return saturate(static_cast<std::int64_t>(a) * (std::int64_t{1} << (To - From)), st);
  } else {
    return saturate(round_shift(a, From - To), st);
  }
}

// a (format Fa) * b (format Fb) in format Fo.
template <int Fo, int Fa, int Fb>
constexpr std::int32_t mul(std::int32_t a, std::int32_t b, Status& st) {
  const std::int64_t p = static_cast<std::int64_t>(a) * b;  // format Fa + Fb, exact, |p| <= 2^62
  constexpr int shift = Fa + Fb - Fo;
  static_assert(shift > -32, "mul: output format too fine for the operands");
  if constexpr (shift >= 1 && shift <= 62) {
    return saturate(round_shift_small(p, shift), st);
  } else {
    return saturate(round_shift(p, shift), st);
  }
}

// a (format Fa) + b (format Fb) in format Fo. Both operands are aligned exactly in int64
// at the finer of their formats (at most 30 bits apart, so |sum| <= 2^62), then rounded
// once.
template <int Fo, int Fa, int Fb>
constexpr std::int32_t add(std::int32_t a, std::int32_t b, Status& st) {
  constexpr int F = Fa > Fb ? Fa : Fb;
  static_assert(F - Fa <= 30 && F - Fb <= 30, "add: operand formats too far apart");
  const std::int64_t s = static_cast<std::int64_t>(a) * (std::int64_t{1} << (F - Fa)) +
                         static_cast<std::int64_t>(b) * (std::int64_t{1} << (F - Fb));
  if constexpr (Fo >= F) {
    static_assert(Fo - F < 32, "add: output format too fine");
    return saturate(shift_left_clamped(s, Fo - F), st);
  } else {
    if constexpr (F - Fo <= 62) {
      return saturate(round_shift_small(s, F - Fo), st);
    } else {
      return saturate(round_shift(s, F - Fo), st);
    }
  }
}

template <int Fo, int Fa, int Fb>
constexpr std::int32_t sub(std::int32_t a, std::int32_t b, Status& st) {
  constexpr int F = Fa > Fb ? Fa : Fb;
  static_assert(F - Fa <= 30 && F - Fb <= 30, "sub: operand formats too far apart");
  const std::int64_t s = static_cast<std::int64_t>(a) * (std::int64_t{1} << (F - Fa)) -
                         static_cast<std::int64_t>(b) * (std::int64_t{1} << (F - Fb));
  if constexpr (Fo >= F) {
    static_assert(Fo - F < 32, "sub: output format too fine");
    return saturate(shift_left_clamped(s, Fo - F), st);
  } else {
    if constexpr (F - Fo <= 62) {
      return saturate(round_shift_small(s, F - Fo), st);
    } else {
      return saturate(round_shift(s, F - Fo), st);
    }
  }
}

// -a in format Fo (-INT32_MIN saturates).
template <int Fo, int Fa>
constexpr std::int32_t neg(std::int32_t a, Status& st) {
  return rescale<Fo, Fa>(saturate(-static_cast<std::int64_t>(a), st), st);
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

}  // namespace tauguard::fx
