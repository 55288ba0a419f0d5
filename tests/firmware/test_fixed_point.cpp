// The fixed-point runtime at its edges: largest and smallest values, rounding of halves,
// saturation in both directions with the sticky flag, and every format conversion.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <utility>
#include <random>
#include <vector>

#include "tauguard/firmware/detector/arith.hpp"
#include "tauguard/firmware/fixed/q_format.hpp"

using namespace tauguard::fx;

namespace {

// Exact reference: v * 2^-n rounded to nearest with ties toward +infinity, floor(x + 1/2), in
// long double (64-bit mantissa: v * 2^-n + 1/2 is exact for |v| < 2^63 and 1 <= n <= 40).
std::int64_t reference_round_shift(std::int64_t v, int n) {
  const long double x = std::ldexp(static_cast<long double>(v), -n);
  return static_cast<std::int64_t>(std::floor(x + 0.5L));
}

// rescale<To, From> for every pair of formats 0..31, indexed [From][To].
using RescaleFn = std::int32_t (*)(std::int32_t, Status&);
template <int From, int... To>
constexpr std::array<RescaleFn, 32> rescale_row(std::integer_sequence<int, To...>) {
  return {&rescale<To, From>...};
}
template <int... From>
constexpr std::array<std::array<RescaleFn, 32>, 32> rescale_table(std::integer_sequence<int, From...>) {
  return {rescale_row<From>(std::make_integer_sequence<int, 32>{})...};
}
constexpr auto kRescale = rescale_table(std::make_integer_sequence<int, 32>{});

}  // namespace

TEST(FixedPoint, RoundShiftRoundsToNearestWithTiesUp) {
  EXPECT_EQ(round_shift(3, 1), 2);    // 1.5 -> 2
  EXPECT_EQ(round_shift(-3, 1), -1);  // -1.5 -> -1 (a tie goes up)
  EXPECT_EQ(round_shift(1, 1), 1);    // 0.5 -> 1
  EXPECT_EQ(round_shift(-1, 1), 0);   // -0.5 -> 0
  EXPECT_EQ(round_shift(5, 2), 1);    // 1.25 -> 1
  EXPECT_EQ(round_shift(-5, 2), -1);  // -1.25 -> -1
  EXPECT_EQ(round_shift(6, 2), 2);    // 1.5 -> 2
  EXPECT_EQ(round_shift(-6, 2), -1);  // -1.5 -> -1
  EXPECT_EQ(round_shift(7, 2), 2);    // 1.75 -> 2
  EXPECT_EQ(round_shift(-7, 2), -2);  // -1.75 -> -2
  EXPECT_EQ(round_shift(INT64_MAX, 63), 1);   // no overflow in the rounding at the top
  EXPECT_EQ(round_shift(INT64_MAX, 1), INT64_MAX / 2 + 1);
  EXPECT_EQ(round_shift(INT64_MIN, 63), -1);
  EXPECT_EQ(round_shift(INT64_MIN, 64), 0);   // -1/2 -> 0
  EXPECT_EQ(round_shift(INT64_MIN, 1), INT64_MIN / 2);
  // The branch-free form for |v| <= 2^62 agrees, ties included.
  for (const std::int64_t v : {std::int64_t{-7}, std::int64_t{-6}, std::int64_t{-3}, std::int64_t{-1}, std::int64_t{3}, std::int64_t{1} << 62, -(std::int64_t{1} << 62)}) {
    for (int n = 1; n <= 62; ++n) EXPECT_EQ(round_shift_small(v, n), round_shift(v, n)) << v << " >> " << n;
  }
  EXPECT_EQ(round_shift(12345, 0), 12345);
  EXPECT_EQ(round_shift(3, -2), 12);
  EXPECT_EQ(round_shift(INT64_MAX / 2, -4), INT64_MAX);  // clamped, then saturates any store
  EXPECT_EQ(round_shift(42, 64), 0);
}

TEST(FixedPoint, RoundShiftMatchesExactRoundingOnRandomValues) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 200000; ++i) {
    const std::int64_t v = static_cast<std::int64_t>(rng()) >> (rng() % 40);
    const int n = 1 + static_cast<int>(rng() % 40);
    ASSERT_EQ(round_shift(v, n), reference_round_shift(v, n)) << v << " >> " << n;
  }
}

TEST(FixedPoint, SaturationIsStickyAndGoesBothWays) {
  Status st;
  EXPECT_EQ(saturate(kMax, st), kMax);
  EXPECT_EQ(saturate(kMin, st), kMin);
  EXPECT_FALSE(st.saturated);
  EXPECT_EQ(saturate(std::int64_t{kMax} + 1, st), kMax);
  EXPECT_TRUE(st.saturated);
  Status st2;
  EXPECT_EQ(saturate(std::int64_t{kMin} - 1, st2), kMin);
  EXPECT_TRUE(st2.saturated);
  EXPECT_EQ(saturate(0, st2), 0);
  EXPECT_TRUE(st2.saturated);  // sticky: a later good store does not clear it
}

TEST(FixedPoint, MultiplyRoundsAndSaturates) {
  Status st;
  // 1.5 (Q30) * 1.5 (Q30) = 2.25 in Q28.
  const std::int32_t a = 3 << 29;
  EXPECT_EQ((mul<28, 30, 30>(a, a, st)), static_cast<std::int32_t>(2.25 * (1 << 28)));
  // Smallest values: 2^-30 * 2^-30 in Q31 rounds to 0; 2^-1 * 2^-30 = 2^-31 exactly.
  EXPECT_EQ((mul<31, 30, 30>(1, 1, st)), 0);
  EXPECT_EQ((mul<31, 30, 30>(1 << 29, 1, st)), 1);
  // A tie: 3 * 2^-31 * 0.5 = 1.5 * 2^-31 rounds to 2 in Q31; -1.5 to -1 (ties go up).
  EXPECT_EQ((mul<31, 31, 31>(3, 1 << 30, st)), 2);
  EXPECT_EQ((mul<31, 31, 31>(-3, 1 << 30, st)), -1);
  EXPECT_FALSE(st.saturated);
  // Largest values: (2^31 - 1)^2 in Q0 from Q15 x Q15 overflows int32 in both signs.
  EXPECT_EQ((mul<0, 15, 15>(kMax, kMax, st)), kMax);
  EXPECT_TRUE(st.saturated);
  Status st2;
  EXPECT_EQ((mul<0, 15, 15>(kMax, kMin, st2)), kMin);
  EXPECT_TRUE(st2.saturated);
  Status st3;
  EXPECT_EQ((mul<30, 0, 0>(kMin, kMin, st3)), kMax);  // output format finer than the product
  EXPECT_TRUE(st3.saturated);
}

// GCC's 128-bit integer (an extension: __extension__ keeps -Wpedantic quiet about it).
__extension__ typedef __int128 Int128;

// mul_dyn (the plan interpreter's and the detector's product) and mul_dyn_exact (its form
// for what its short forms do not cover) against exact arithmetic in __int128 for every
// product shift the formats allow, from exact multiplies (shift < 0) through the
// pre-shifted form (1..32, where |a| < 2^(shift-1)) and the high-word form (33..62) to
// shifts past the product's width: the value, and whether the flag goes up.
TEST(FixedPoint, MulDynRoundsAndSaturatesExactlyAtEveryShift) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<std::int32_t> any(INT32_MIN, INT32_MAX);
  int saturated = 0, exact = 0, pre_shifted = 0, not_pre_shifted = 0;
  for (int shift = -31; shift <= 70; ++shift) {
    for (int i = 0; i < 3000; ++i) {
      const std::int32_t a = i == 0 ? kMin : any(rng) >> (rng() % 32);
      const std::int32_t b = i == 0 ? kMin : (i == 1 ? kMax : any(rng) >> (rng() % 32));
      const Int128 p = static_cast<Int128>(a) * b;
      Int128 r = 0;
      if (shift <= 0) {
        r = p * (static_cast<Int128>(1) << -shift);
      } else {
        const Int128 q = (p + (static_cast<Int128>(1) << (shift - 1)));
        r = q >= 0 ? q >> shift : -((-q + (static_cast<Int128>(1) << shift) - 1) >> shift);  // floor
      }
      const bool clamps = r > kMax || r < kMin;
      const std::int32_t expect = clamps ? (r > 0 ? kMax : kMin) : static_cast<std::int32_t>(r);
      Status st;
      // fa + fb - fo = shift, with fo = 20 like the detector's signals.
      const std::int32_t got = mul_dyn(a, b, 20, shift, 20, st);
      ASSERT_EQ(got, expect) << a << " * " << b << " >> " << shift;
      ASSERT_EQ(st.saturated, clamps) << a << " * " << b << " >> " << shift;
      Status st_exact;
      ASSERT_EQ(mul_dyn_exact(a, b, 20, shift, 20, st_exact), expect) << a << " * " << b << " >> " << shift;
      ASSERT_EQ(st_exact.saturated, clamps) << a << " * " << b << " >> " << shift;
      saturated += clamps;
      exact += !clamps;
      if (shift >= 1 && shift <= 32) {
        const bool fits = static_cast<std::int64_t>(a) * (std::int64_t{1} << (32 - shift)) >= kMin &&
                          static_cast<std::int64_t>(a) * (std::int64_t{1} << (32 - shift)) <= kMax;
        pre_shifted += fits;
        not_pre_shifted += !fits;
      }
    }
  }
  EXPECT_GT(saturated, 10000);  // both outcomes were exercised at many shifts
  EXPECT_GT(exact, 100000);
  EXPECT_GT(pre_shifted, 20000);  // and both ways of mul_dyn at shifts 1..32
  EXPECT_GT(not_pre_shifted, 20000);
}

// The truncating forms (the generated code's arithmetic, fx::proven::'s reference) against
// floor in __int128: products at every shift, sums with operands up to 30 bits apart and the
// output up to 40 bits coarser or 20 finer, and format changes; the value and the flag.
Int128 floor_exact(Int128 v, int shift) {
  if (shift <= 0) return v * (static_cast<Int128>(1) << -shift);
  return v >= 0 ? v >> shift : -((-v + (static_cast<Int128>(1) << shift) - 1) >> shift);
}
std::int32_t clamp_exact(Int128 r) { return r > kMax ? kMax : (r < kMin ? kMin : static_cast<std::int32_t>(r)); }

TEST(FixedPoint, FloorFormsTruncateAndSaturateExactly) {
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<std::int32_t> any(INT32_MIN, INT32_MAX);
  int saturated = 0, exact = 0, negative_inexact = 0;
  for (int shift = -31; shift <= 70; ++shift) {
    for (int i = 0; i < 2000; ++i) {
      const std::int32_t a = i == 0 ? kMin : any(rng) >> (rng() % 32);
      const std::int32_t b = i == 0 ? kMin : (i == 1 ? kMax : any(rng) >> (rng() % 32));
      const Int128 r = floor_exact(static_cast<Int128>(a) * b, shift);
      const bool clamps = r > kMax || r < kMin;
      Status st;
      ASSERT_EQ(mul_floor_dyn(a, b, 20, shift, 20, st), clamp_exact(r)) << a << " * " << b << " >> " << shift;
      ASSERT_EQ(st.saturated, clamps) << a << " * " << b << " >> " << shift;
      saturated += clamps;
      exact += !clamps;
      // Toward -infinity, not toward zero: an inexact negative product ends below its value.
      const Int128 p = static_cast<Int128>(a) * b;
      if (!clamps && shift > 0 && shift < 100 && p < 0 && p % (static_cast<Int128>(1) << shift) != 0) {
        ++negative_inexact;
        ASSERT_LT(r * (static_cast<Int128>(1) << shift), p) << a << " * " << b << " >> " << shift;
      }
    }
  }
  EXPECT_GT(saturated, 10000);
  EXPECT_GT(exact, 100000);
  EXPECT_GT(negative_inexact, 10000);
  for (int i = 0; i < 200000; ++i) {
    const std::int32_t a = any(rng) >> (rng() % 32), b = any(rng) >> (rng() % 32);
    const int fa = static_cast<int>(rng() % 61) - 10, fb = fa + static_cast<int>(rng() % 61) - 30;
    const int f = fa > fb ? fa : fb, fo = f - 40 + static_cast<int>(rng() % 61);
    for (const bool subtract : {false, true}) {
      const Int128 x = static_cast<Int128>(a) << (f - fa), y = static_cast<Int128>(b) << (f - fb);
      const Int128 r = floor_exact(subtract ? x - y : x + y, f - fo);
      Status st;
      ASSERT_EQ(add_floor_dyn(a, b, fa, fb, fo, subtract, st), clamp_exact(r)) << a << (subtract ? " - " : " + ") << b;
      ASSERT_EQ(st.saturated, r > kMax || r < kMin);
    }
    const int to = fa - 40 + static_cast<int>(rng() % 71);
    if (to - fa < 32) {
      const Int128 r = floor_exact(a, fa - to);
      Status st;
      ASSERT_EQ(rescale_floor_dyn(a, fa, to, st), clamp_exact(r)) << a << " Q" << fa << " -> Q" << to;
      ASSERT_EQ(st.saturated, r > kMax || r < kMin);
      const Int128 rn = floor_exact(-static_cast<Int128>(a), fa - to);
      Status sn;
      // -INT32_MIN saturates before the format change, which the flag reports.
      const std::int32_t expect_neg = a == kMin ? rescale_floor_dyn(kMax, fa, to, sn) : clamp_exact(rn);
      Status sn2;
      ASSERT_EQ(neg_floor_dyn(a, fa, to, sn2), expect_neg) << "-" << a;
      const Int128 ra = floor_exact(a < 0 ? -static_cast<Int128>(a) : a, fa - to);
      Status sa;
      if (a != kMin) {
        ASSERT_EQ(abs_floor_dyn(a, fa, to, sa), clamp_exact(ra)) << "|" << a << "|";
      }
    }
  }
}

TEST(FixedPoint, AddAndSubAlignFormatsExactlyAndSaturate) {
  Status st;
  // 1.0 (Q30) + 0.25 (Q20) = 1.25 in Q29.
  EXPECT_EQ((add<29, 30, 20>(1 << 30, 1 << 18, st)), static_cast<std::int32_t>(1.25 * (1 << 29)));
  // 2^-30 + 2^-30 in Q29 is exactly 2^-29.
  EXPECT_EQ((add<29, 30, 30>(1, 1, st)), 1);
  // 2^-30 in Q29 is a tie: rounds up, whatever the sign.
  EXPECT_EQ((add<29, 30, 30>(1, 0, st)), 1);
  EXPECT_EQ((add<29, 30, 30>(-1, 0, st)), 0);
  EXPECT_EQ((sub<29, 30, 30>(0, 1, st)), 0);
  EXPECT_EQ((sub<29, 30, 30>(0, 3, st)), -1);
  EXPECT_EQ((sub<30, 30, 30>(kMax, kMax, st)), 0);
  EXPECT_FALSE(st.saturated);
  EXPECT_EQ((add<30, 30, 30>(kMax, 1, st)), kMax);
  EXPECT_TRUE(st.saturated);
  Status st2;
  EXPECT_EQ((sub<30, 30, 30>(kMin, 1, st2)), kMin);
  EXPECT_TRUE(st2.saturated);
  Status st3;
  // Coarse to fine: 2^31 - 1 in Q0 to Q31 cannot fit, saturates even through the clamp.
  EXPECT_EQ((add<31, 0, 0>(kMax, kMax, st3)), kMax);
  EXPECT_TRUE(st3.saturated);
}

TEST(FixedPoint, NegationSaturatesOnlyAtTheMostNegativeValue) {
  Status st;
  EXPECT_EQ((neg<30, 30>(kMax, st)), -kMax);
  EXPECT_EQ((neg<30, 30>(5, st)), -5);
  EXPECT_FALSE(st.saturated);
  EXPECT_EQ((neg<30, 30>(kMin, st)), kMax);
  EXPECT_TRUE(st.saturated);
}

TEST(FixedPoint, EveryFormatConversionRoundsOrSaturates) {
  // All pairs of formats from Q0 to Q31: converting a value to a finer format and back is
  // exact when it fits, and rounding to a coarser format is within half a step.
  std::mt19937_64 rng(2);
  for (int from = 0; from <= 31; ++from) {
    for (int to = 0; to <= 31; ++to) {
      for (int trial = 0; trial < 200; ++trial) {
        const std::int32_t raw = static_cast<std::int32_t>(rng());
        Status st;
        std::int64_t expect = 0;
        if (to >= from) {
          expect = static_cast<std::int64_t>(raw) * (std::int64_t{1} << (to - from));
        } else {
          expect = reference_round_shift(raw, from - to);
        }
        const bool overflow = expect > kMax || expect < kMin;
        const std::int32_t got = kRescale[static_cast<std::size_t>(from)][static_cast<std::size_t>(to)](raw, st);
        ASSERT_EQ(st.saturated, overflow) << from << " -> " << to << " raw " << raw;
        ASSERT_EQ(got, overflow ? (expect > 0 ? kMax : kMin) : expect) << from << " -> " << to << " raw " << raw;
      }
    }
  }
}

TEST(FixedPoint, TypedWrappersCarryTheirFormats) {
  Status st;
  const Q<30> half{1 << 29};
  const Q<28> two{2 << 28};
  const Q<29> one = operator_mul<29>(half, two, st);
  EXPECT_EQ(one.raw, 1 << 29);
  const Q<29> one_and_half = operator_add<29>(one, half, st);
  EXPECT_EQ(one_and_half.raw, 3 << 28);
  const Q<30> back = convert<30>(one_and_half, st);
  EXPECT_EQ(back.raw, 3 << 29);
  EXPECT_FALSE(st.saturated);
}

// fx::proven:: (generated code, values in range by proof) truncates exactly like the
// saturating *_floor_dyn forms wherever those do not clamp, over random operands whose
// results land anywhere in int32, in formats like the generator's (shifts below 0, 1..62 and
// 63+).
template <int Fo, int Fa, int Fb>
void expect_proven_matches_saturating(std::mt19937_64& rng, int& compared) {
  std::uniform_int_distribution<std::int32_t> any(INT32_MIN, INT32_MAX);
  for (int i = 0; i < 4000; ++i) {
    // Operands of every magnitude: a random bit length, so results are not all clamped.
    const std::int32_t a = any(rng) >> (rng() % 32), b = any(rng) >> (rng() % 32);
    // The proof's premise: a proven value is never INT32_MIN (|raw| < 2^31).
    if (a == INT32_MIN || b == INT32_MIN) continue;
    Status st;
    const std::int32_t m = mul_floor_dyn(a, b, Fa, Fb, Fo, st);
    if (!st.saturated) {
      ASSERT_EQ((proven::mul<Fo, Fa, Fb>(a, b)), m) << a << " * " << b;
      ++compared;
    }
    if constexpr (Fa - Fb <= 30 && Fb - Fa <= 30) {
      Status s2, s3;
      const std::int32_t s = add_floor_dyn(a, b, Fa, Fb, Fo, false, s2);
      if (!s2.saturated) {
        ASSERT_EQ((proven::add<Fo, Fa, Fb>(a, b)), s) << a << " + " << b;
        ++compared;
      }
      const std::int32_t d = add_floor_dyn(a, b, Fa, Fb, Fo, true, s3);
      if (!s3.saturated) {
        ASSERT_EQ((proven::sub<Fo, Fa, Fb>(a, b)), d) << a << " - " << b;
        ++compared;
      }
    }
    if constexpr (Fo - Fa < 32 && Fa - Fo < 64) {
      Status s4, s5, s6;
      const std::int32_t n = neg_floor_dyn(a, Fa, Fo, s4);
      if (!s4.saturated) {
        ASSERT_EQ((proven::neg<Fo, Fa>(a)), n) << "-" << a;
        ++compared;
      }
      const std::int32_t v = abs_floor_dyn(a, Fa, Fo, s5);
      if (!s5.saturated) {
        ASSERT_EQ((proven::abs<Fo, Fa>(a)), v) << "|" << a << "|";
        ++compared;
      }
      const std::int32_t r = rescale_floor_dyn(a, Fa, Fo, s6);
      if (!s6.saturated) {
        ASSERT_EQ((proven::rescale<Fo, Fa>(a)), r) << a;
        ++compared;
      }
    }
  }
}

TEST(FixedPoint, ProvenOperationsTruncateLikeTheSaturatingOnesWhereTheseDoNotClamp) {
  std::mt19937_64 rng(11);
  int compared = 0;
  expect_proven_matches_saturating<29, 29, 30>(rng, compared);   // the generator's usual shift: 30
  expect_proven_matches_saturating<27, 28, 29>(rng, compared);
  expect_proven_matches_saturating<20, 20, 20>(rng, compared);
  expect_proven_matches_saturating<30, 10, 12>(rng, compared);   // product shift < 0: exact multiply
  expect_proven_matches_saturating<0, 31, 31>(rng, compared);    // shift 62
  expect_proven_matches_saturating<-20, 60, 30>(rng, compared);  // shift 110: truncates to 0 or -1
  expect_proven_matches_saturating<41, 40, 10>(rng, compared);   // add: 30 bits apart, finer output
  expect_proven_matches_saturating<-5, 26, 0>(rng, compared);    // add/neg: coarser by 31 bits
  EXPECT_GT(compared, 100000);  // the comparison ran on many unclamped results
}

// Every branch of proven::add_or_sub and proven::mul: the output n = 0..6 bits coarser than
// the finer operand, which is either one and up to 8 bits finer (the coarser operand's
// alignment below, at and above n), and product shifts from 20 to 42.
template <int Fa, int Fb, int... N>
void expect_proven_matches_for_shifts(std::mt19937_64& rng, int& compared) {
  (expect_proven_matches_saturating<(Fa > Fb ? Fa : Fb) - N, Fa, Fb>(rng, compared), ...);
}
template <int Fa, int... Fb>
void expect_proven_matches_for_pairs(std::mt19937_64& rng, int& compared) {
  (expect_proven_matches_for_shifts<Fa, Fb, 0, 1, 2, 3, 4, 6>(rng, compared), ...);
}

TEST(FixedPoint, ProvenFastFormsTruncateLikeTheInt64FormInEveryBranch) {
  std::mt19937_64 rng(12);
  int compared = 0;
  expect_proven_matches_for_pairs<28, 20, 22, 24, 25, 26, 27, 28, 29, 30, 31, 32, 34, 36>(rng, compared);
  EXPECT_GT(compared, 1000000);
}

TEST(FixedPoint, ProvenOperationsDoNotClampOutsideTheirProof) {
  // What the saturating operations are for: outside a proven range, proven:: wraps (its
  // callers must not get there), while mul clamps and raises the flag.
  Status st;
  EXPECT_EQ((mul<30, 30, 30>(kMax, kMax, st)), kMax);
  EXPECT_TRUE(st.saturated);
  EXPECT_NE((proven::mul<30, 30, 30>(kMax, kMax)), kMax);
}

// A zero coefficient (an unused gain, a link without viscous friction) gets a format whose
// products take mul_dyn's high-word form; every product with it is 0, with no flag, and it
// is 0 as a signal.
TEST(FixedPoint, ZeroCoefficientMultipliesToZeroInTheHighWordForm) {
  using A = tauguard::detector::FixedArith;
  const A::Coef z = A::coef(0.0);
  EXPECT_EQ(z.raw, 0);
  EXPECT_EQ(z.frac, A::kZeroCoefFrac);
  EXPECT_GT(A::kSignalFrac + z.frac - A::kSignalFrac, 32);  // the high-word branch
  EXPECT_LE(A::kAngleFrac + z.frac - A::kSignalFrac, 62);
  Status st;
  for (const std::int32_t v : {kMin, kMin + 1, -1, 0, 1, kMax}) {
    EXPECT_EQ(A::scale({v}, z, st).raw, 0) << v;
    EXPECT_EQ(A::angle_difference_scaled(v / 2, -(v / 2), z, st).raw, 0) << v;
  }
  EXPECT_EQ(A::from_coef(z, st).raw, 0);
  EXPECT_FALSE(st.saturated);
}

// FixedArith::round_index (the velocity table's nearest bin) in two int32 shifts against
// floor(x + 1/2) in int64, on every edge and on random values of both signs.
TEST(FixedPoint, RoundIndexIsFloorOfXPlusAHalf) {
  using A = tauguard::detector::FixedArith;
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<std::int32_t> any(INT32_MIN, INT32_MAX);
  std::vector<std::int32_t> values = {kMin, kMin + 1, -(1 << 19) - 1, -(1 << 19), -(1 << 19) + 1, -1, 0, 1,
                                      (1 << 19) - 1, 1 << 19, (1 << 19) + 1, 3 << 19, -(3 << 19), kMax - 1, kMax};
  for (int i = 0; i < 200000; ++i) values.push_back(any(rng) >> (rng() % 12));
  for (const std::int32_t v : values) {
    const auto expect = static_cast<int>((static_cast<std::int64_t>(v) + (1 << 19)) >> 20);
    ASSERT_EQ(A::round_index({v}), expect) << v;
  }
}

// The detector's own sums (FixedArith::add, sub, neg: int32 with the overflow flag) against
// the int64 sum saturated, on random values and on every edge pair.
TEST(FixedPoint, DetectorSumsSaturateLikeTheInt64Sum) {
  using A = tauguard::detector::FixedArith;
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::int32_t> any(INT32_MIN, INT32_MAX);
  std::vector<std::int32_t> values = {kMin, kMin + 1, -1, 0, 1, kMax - 1, kMax};
  for (int i = 0; i < 2000; ++i) values.push_back(any(rng) >> (rng() % 4));
  int clamped = 0;
  for (const std::int32_t a : values) {
    for (std::size_t k = 0; k < values.size(); k += 13) {
      const std::int32_t b = values[k];
      Status ref_add, ref_sub, got_add, got_sub;
      const std::int32_t sum = saturate(static_cast<std::int64_t>(a) + b, ref_add);
      const std::int32_t diff = saturate(static_cast<std::int64_t>(a) - b, ref_sub);
      ASSERT_EQ(A::add({a}, {b}, got_add).raw, sum) << a << " + " << b;
      ASSERT_EQ(got_add.saturated, ref_add.saturated) << a << " + " << b;
      ASSERT_EQ(A::sub({a}, {b}, got_sub).raw, diff) << a << " - " << b;
      ASSERT_EQ(got_sub.saturated, ref_sub.saturated) << a << " - " << b;
      clamped += ref_add.saturated + ref_sub.saturated;
    }
    Status ref_neg, got_neg;
    ASSERT_EQ(A::neg({a}, got_neg).raw, saturate(-static_cast<std::int64_t>(a), ref_neg)) << a;
    ASSERT_EQ(got_neg.saturated, ref_neg.saturated) << a;
  }
  EXPECT_GT(clamped, 1000);  // both outcomes were exercised
}

// The lags' weights (FixedArith::Weight, Q32): weight() rounds w 2^32 (1/2 is one unit
// below), and weigh(a, w) is a w rounded to Q20, ties up, against __int128 on random values
// and on the edges (a = INT32_MIN or INT32_MAX, w at its largest), with no saturation.
TEST(FixedPoint, WeightsAreQ32AndWeighRoundsTheHighWord) {
  using A = tauguard::detector::FixedArith;
  EXPECT_EQ(A::weight(0.0).raw, 0);
  EXPECT_EQ(A::weight(0.25).raw, 1 << 30);
  EXPECT_EQ(A::weight(0.0125).raw, static_cast<std::int32_t>(std::llround(0.0125 * 4294967296.0)));
  EXPECT_EQ(A::weight(0.5).raw, kMax);
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::int32_t> any(INT32_MIN, INT32_MAX), weight(0, INT32_MAX);
  std::vector<std::int32_t> signals = {kMin, kMin + 1, -1, 0, 1, kMax};
  std::vector<std::int32_t> weights = {0, 1, 1 << 30, kMax};
  for (int i = 0; i < 3000; ++i) signals.push_back(any(rng) >> (rng() % 24));
  for (int i = 0; i < 300; ++i) weights.push_back(weight(rng) >> (rng() % 24));
  int ties = 0;
  for (const std::int32_t a : signals) {
    for (const std::int32_t w : weights) {
      const Int128 p = static_cast<Int128>(a) * w;
      const Int128 q = p + (static_cast<Int128>(1) << 31);
      const auto expect = static_cast<std::int32_t>(q >= 0 ? q >> 32 : -((-q + (static_cast<Int128>(1) << 32) - 1) >> 32));
      ASSERT_EQ(A::weigh({a}, {w}).raw, expect) << a << " * " << w;
      ties += (p & 0xFFFFFFFF) == 0x80000000;
    }
  }
  EXPECT_GT(ties, 0);  // ties were exercised (a = INT32_MIN with w = 1 is one)
}
