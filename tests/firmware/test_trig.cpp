// Fixed-point sin/cos: the maximum error over 2e7 angles across the whole Q28 input range
// against the exact value of the same Q28 input (long double), and exact quadrant values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tauguard/firmware/fixed/trig.hpp"

using tauguard::fx::sincos_q28;

namespace {

constexpr long double kQ28 = 268435456.0L;     // 2^28
constexpr long double kQ30 = 1073741824.0L;    // 2^30

}  // namespace

TEST(FixedTrig, MaximumErrorOverTheWholeRangeIsUnder5e9) {
  long double worst_sin = 0, worst_cos = 0;
  std::int32_t worst_at = 0;
  // A stride that is odd and not a multiple of any small period, so the sweep hits every
  // residue class of the reduction; plus both ends of the range.
  const std::int64_t stride = 211;
  for (std::int64_t raw = INT32_MIN; raw <= INT32_MAX; raw += stride) {
    const auto sc = sincos_q28(static_cast<std::int32_t>(raw));
    const long double x = static_cast<long double>(raw) / kQ28;
    const long double es = std::fabs(sc.sin_q30 / kQ30 - std::sin(x));
    const long double ec = std::fabs(sc.cos_q30 / kQ30 - std::cos(x));
    if (es > worst_sin) {
      worst_sin = es;
      worst_at = static_cast<std::int32_t>(raw);
    }
    if (ec > worst_cos) worst_cos = ec;
  }
  for (std::int32_t raw : {INT32_MIN, INT32_MIN + 1, -1, 0, 1, INT32_MAX - 1, INT32_MAX}) {
    const auto sc = sincos_q28(raw);
    const long double x = static_cast<long double>(raw) / kQ28;
    worst_sin = std::max(worst_sin, std::fabs(sc.sin_q30 / kQ30 - std::sin(x)));
    worst_cos = std::max(worst_cos, std::fabs(sc.cos_q30 / kQ30 - std::cos(x)));
  }
  std::printf("fixed sin/cos over 2.0e7 angles in [-8, 8) rad: max |error| sin %.3Le (at %.9Lf rad), cos %.3Le\n",
              worst_sin, worst_at / kQ28, worst_cos);
  EXPECT_LT(worst_sin, 5e-9);
  EXPECT_LT(worst_cos, 5e-9);
}

TEST(FixedTrig, QuadrantsAndSpecialAngles) {
  const auto zero = sincos_q28(0);
  EXPECT_EQ(zero.sin_q30, 0);
  EXPECT_EQ(zero.cos_q30, 1 << 30);  // exactly 1
  const std::int32_t half_pi = static_cast<std::int32_t>(std::lround(1.5707963267948966 * 268435456.0));
  const auto q1 = sincos_q28(half_pi);
  EXPECT_NEAR(q1.sin_q30 / 1073741824.0, 1.0, 2e-9);
  EXPECT_NEAR(q1.cos_q30 / 1073741824.0, 0.0, 5e-9);
  const auto qm = sincos_q28(-half_pi);
  EXPECT_NEAR(qm.sin_q30 / 1073741824.0, -1.0, 2e-9);
  // Odd and even symmetry hold exactly (computed on |angle|, signed last), over a sweep.
  for (std::int64_t raw = 1; raw <= INT32_MAX; raw += 1000003) {
    const auto r = static_cast<std::int32_t>(raw);
    ASSERT_EQ(sincos_q28(-r).sin_q30, -sincos_q28(r).sin_q30) << raw;
    ASSERT_EQ(sincos_q28(-r).cos_q30, sincos_q28(r).cos_q30) << raw;
  }
}
