// sin and cos of a joint angle in fixed point, integer-only.
//
// Input: the angle in Q<28> (rad, [-8, 8), resolution 3.7e-9 rad). Output: sin and cos in
// Q<30>. Method: on |angle| (sin is odd, cos even: the sign is applied last, so both
// symmetries hold exactly whatever the rounding), k = round(|angle| * 2/pi), r = |angle| -
// k pi/2 computed in Q60 (pi/2 to 2^-61), so |r| <= pi/4; Taylor polynomials of degree 9
// (sin, as r - r z P(z) with z = r^2) and 10 (cos) in Q31, every Horner step a 32 x 32-bit
// product (int32 operands, below 1 in magnitude); the quadrant k mod 4 permutes and signs
// them.
//
// Error against the exact sin/cos of the Q28 input, worst case by analysis:
//   truncation  (pi/4)^11/11! = 1.7e-9 (sin), (pi/4)^12/12! = 1.1e-10 (cos);
//   reduction   r rounded to Q31: 2^-32 = 2.3e-10 (times |cos| <= 1);
//   Horner      6 roundings of 2^-32 and coefficient roundings of at most 2^-32 each,
//               each scaled by |z|^k <= 1: under 2.4e-9;
//   output      rounding to Q30: 2^-31 = 4.7e-10;
//   in all under 5e-9, 20 times inside the 1e-7 required of it (CMSIS-DSP's table sine:
//   about 2e-5). tests/firmware/test_trig.cpp measures the maximum over 2e7 angles.
#pragma once

#include <cstdint>

#include "fixed/q_format.hpp"

namespace tauguard::fx {

struct SinCos {
  std::int32_t sin_q30;
  std::int32_t cos_q30;
};

namespace trig_detail {

inline constexpr std::int64_t kTwoOverPiQ32 = 2734261102;           // round(2/pi * 2^32)
inline constexpr std::int64_t kPiHalfQ60 = 1811004864519280711;     // round(pi/2 * 2^60)
inline constexpr std::int64_t kOneQ31 = std::int64_t{1} << 31;
// round(2^31 / k!) for the Taylor terms.
inline constexpr std::int32_t kInv3 = 357913941, kInv5 = 17895697, kInv7 = 426088, kInv9 = 5918;
inline constexpr std::int32_t kInv2 = 1073741824, kInv4 = 89478485, kInv6 = 2982616, kInv8 = 53261,
                              kInv10 = 592;

// a * b for Q31 operands below 1 in magnitude, rounded back to Q31 (ties up): |a b| < 2^62,
// so the result fits int32; one SMULL on a Cortex-M.
constexpr std::int32_t mul31(std::int32_t a, std::int32_t b) {
  const std::int64_t p = static_cast<std::int64_t>(a) * b;
  return static_cast<std::int32_t>((p >> 31) + ((p >> 30) & 1));
}

}  // namespace trig_detail

constexpr SinCos sincos_q28(std::int32_t angle_q28) {
  using namespace trig_detail;
  const bool negative = angle_q28 < 0;
  const std::int64_t x = negative ? -static_cast<std::int64_t>(angle_q28) : angle_q28;  // [0, 2^31]
  // x * 2/pi < 2^31 * 2^32: fits; k in [0, 5].
  const std::int64_t k = round_shift(x * kTwoOverPiQ32, 28 + 32);
  // r in Q60: x * 2^32 reaches 2^63 for x = 2^31, so the difference is formed modulo 2^64;
  // the result, |r| <= pi/4 (+ a few ulp), is far inside int64, so it is exact.
  const auto r60 = static_cast<std::int64_t>((static_cast<std::uint64_t>(x) << 32) - static_cast<std::uint64_t>(k) * static_cast<std::uint64_t>(kPiHalfQ60));
  const auto r = static_cast<std::int32_t>(round_shift(r60, 29));  // Q31, |r| < 0.79
  const std::int32_t z = mul31(r, r);
  // sin r = r - r z (1/3! - z (1/5! - z (1/7! - z/9!)))
  std::int32_t ps = kInv7 - mul31(z, kInv9);
  ps = kInv5 - mul31(z, ps);
  ps = kInv3 - mul31(z, ps);
  const std::int64_t s = r - mul31(r, mul31(z, ps));
  // cos r = 1 - z (1/2! - z (1/4! - z (1/6! - z (1/8! - z/10!)))); 1 is 2^31: int64.
  std::int32_t pc = kInv8 - mul31(z, kInv10);
  pc = kInv6 - mul31(z, pc);
  pc = kInv4 - mul31(z, pc);
  pc = kInv2 - mul31(z, pc);
  const std::int64_t c = kOneQ31 - mul31(z, pc);
  std::int64_t sin31 = 0, cos31 = 0;
  switch (static_cast<int>(k % 4)) {
    case 0: sin31 = s; cos31 = c; break;
    case 1: sin31 = c; cos31 = -s; break;
    case 2: sin31 = -s; cos31 = -c; break;
    default: sin31 = -c; cos31 = s; break;
  }
  // |value| <= 1 + 2^-30 in Q30 always fits int32: no saturation is possible here.
  const auto sin30 = static_cast<std::int32_t>(round_shift(sin31, 1));
  return {negative ? -sin30 : sin30, static_cast<std::int32_t>(round_shift(cos31, 1))};
}

}  // namespace tauguard::fx
