// The detector's signal path on its own: the velocity/acceleration estimate through the
// designed filters (unit DC gain: a constant-velocity ramp gives exactly its velocity once
// settled; a sine comes out with the filter's designed gain and delay), and the friction
// models: asymmetric Coulomb with viscous and dead band, and LuGre against a fine-step
// Runge-Kutta integration of eq. 5.4.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <memory>

#include "tauguard/firmware/detector/config.hpp"
#include "lwr4/lwr4_detector.hpp"
#include "tauguard/firmware/detector/friction.hpp"
#include "tauguard/firmware/detector/sos_filter.hpp"
#include "tauguard/codegen/filters/butterworth.hpp"
#include "tauguard/firmware/generated/filters/butterworth5_20hz_1khz.hpp"
#include "support/detector_harness.hpp"

namespace tauguard::detector {
namespace {

template <class Arith>
class Signals : public ::testing::Test {};
using Arithmetics = ::testing::Types<DoubleArith, FixedArith>;
TYPED_TEST_SUITE(Signals, Arithmetics);

constexpr double kT = 1e-3;

TYPED_TEST(Signals, VelocityFilterHasUnitDcGainAndItsDesignedResponse) {
  using A = TypeParam;
  const SosDesign& d = generated::filters::kButterworth5_20Hz1Khz;
  fx::Status st;
  SosFilter<A, 4> ramp{}, sine{};
  const double f = 5.0, amp = 0.8;
  double worst_ramp = 0, worst_sine = 0;
  const std::complex<double> h = codegen::filters::response_at(d, f, 1 / kT);
  for (int k = 0; k < 4000; ++k) {
    const double t = k * kT;
    const double v = test::to_double<A>(ramp.step(d, A::signal(0.5), st));
    if (t > 1.0) worst_ramp = std::max(worst_ramp, std::abs(v - 0.5));
    const double y = test::to_double<A>(sine.step(d, A::signal(amp * std::sin(2 * M_PI * f * t)), st));
    if (t > 1.0) {
      const double expected = amp * std::abs(h) * std::sin(2 * M_PI * f * t + std::arg(h));
      worst_sine = std::max(worst_sine, std::abs(y - expected));
    }
  }
  EXPECT_FALSE(st.saturated);
  // Unit DC gain, exact in Q29; what remains in fixed point is the rounding dead band of
  // each section: a constant input can rest up to half an LSB of its Q24 history over
  // (1 + a1 + a2) away from it (the section's DC gain from its output rounding), plus
  // the final rounding to Q20.
  double dead_band = std::ldexp(1.0, -21);
  for (int i = 0; i < d.sections; ++i) dead_band += std::ldexp(0.5, -24) / (1 + d.section[i].a1 + d.section[i].a2);
  EXPECT_LE(worst_ramp, A::kIsFixed ? dead_band : 1e-12);
  EXPECT_LT(worst_sine, A::kIsFixed ? 2e-5 : 1e-9);
}

// The fixed-point section sums five int64 products exactly even where a partial sum leaves
// int64: b0 x + b1 x1 + b2 x2 passes 2^63 by 8.6e11 and - a1 y1 - a2 y2 (a1 = a2 = y1 = y2 =
// INT32_MIN: 2^62 each) bring it back; the output is the exact sum rounded. Where the exact
// sum stays beyond int64 the output saturates toward its sign and the flag goes up.
TEST(SosFilterFixed, SumsItsProductsExactlyAcrossInt64AndSaturatesBeyondIt) {
  constexpr std::int32_t kC = INT32_MAX;  // 4 - 2^-29 in Q29
  constexpr std::int32_t kX = 1431655776, kT = 1431655961;  // Q24; kX is a Q20 input times 16
  SosDesign d;
  d.sections = 1;
  d.section_q29[0] = {kC, kC, kC, INT32_MIN, INT32_MIN};
  using F = SosFilter<FixedArith, 4>;
  F f{};
  f.past[0] = {kT, kT};  // the input's last two values
  f.past[1] = {INT32_MIN, INT32_MIN};  // the section's last two outputs
  // The exact sum, and that its partial sum really passed int64's top.
  const __int128 partial = static_cast<__int128>(kC) * kX + static_cast<__int128>(kC) * kT * 2;
  const __int128 exact = partial - (static_cast<__int128>(1) << 63);
  ASSERT_GT(partial, static_cast<__int128>(INT64_MAX));
  fx::Status st;
  const std::int32_t out = f.step(d, FixedArith::Signal{kX >> 4}, st).raw;
  const auto y = static_cast<std::int32_t>((exact + (1 << 28)) >> 29);  // Q24, ties up
  EXPECT_FALSE(st.saturated);
  EXPECT_EQ(y, 1600);
  EXPECT_EQ(f.past[1].v1, y);
  EXPECT_EQ(f.past[0].v1, kX);  // the input moved on by one sample
  EXPECT_EQ(f.past[0].v2, kT);
  EXPECT_EQ(out, 100);  // 1600 in Q24 is 100 in Q20
  // All five products of one sign: about 5 * 2^62, beyond int64, up and down.
  for (const int sign : {1, -1}) {
    F g{};
    const std::int32_t v = sign * kX;
    g.past[0] = {v, v};
    g.past[1] = {v, v};
    fx::Status st2;
    g.step(d, FixedArith::Signal{v >> 4}, st2);
    EXPECT_TRUE(st2.saturated) << sign;
    EXPECT_EQ(g.past[1].v1, sign > 0 ? fx::kMax : fx::kMin) << sign;
  }
}

// The unchecked sums are for designs whose sums cannot leave int64: every shipped
// Butterworth qualifies, the extreme section above does not, and on the shipped design the
// unchecked and the checked sums give the same outputs bit for bit over a noisy run.
TEST(SosFilterFixed, UncheckedSumsOnlyWhereTheyCannotOverflowAndEqualTheCheckedOnes) {
  using F = SosFilter<FixedArith, 4>;
  const SosDesign& d = generated::filters::kButterworth5_20Hz1Khz;
  EXPECT_TRUE(F::sums_fit_int64(d));
  SosDesign big;
  big.sections = 1;
  big.section_q29[0] = {INT32_MAX, INT32_MAX, INT32_MAX, INT32_MIN, INT32_MIN};
  EXPECT_FALSE(F::sums_fit_int64(big));
  big.section_q29[0] = {1 << 29, 1 << 30, 1 << 29, (1 << 30) + (1 << 29), (1 << 29) - 1};  // sum |c| just under 8
  EXPECT_TRUE(F::sums_fit_int64(big));
  big.section_q29[0].a2 = 1 << 29;  // exactly 8: no longer provably safe
  EXPECT_FALSE(F::sums_fit_int64(big));
  big.section_q29[0] = {0, 0, 0, INT32_MIN, 0};  // small sum, but -a1 would not exist in int32
  EXPECT_FALSE(F::sums_fit_int64(big));
  big.section_q29[0] = {0, 0, 0, INT32_MIN + 1, 0};
  EXPECT_TRUE(F::sums_fit_int64(big));
  F fast{}, checked{};
  fx::Status st_fast, st_checked;
  std::uint64_t x = 12345;
  for (int k = 0; k < 20000; ++k) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    const FixedArith::Signal in{static_cast<std::int32_t>(x >> 37) - (1 << 26)};  // +-64 rad/s in Q20
    ASSERT_EQ(fast.step(d, sos_unchecked_sums(d), in, st_fast).raw, checked.step(d, in, st_checked).raw) << k;
  }
  EXPECT_FALSE(st_fast.saturated);
  EXPECT_FALSE(st_checked.saturated);
}

// The detector reads each design's unchecked form from its Config, which quantize() makes
// once per design: usable for the shipped filters (the sections with a1 and a2 negated),
// not for a design whose sums could leave int64 (the checked sums then run), and not in a
// Config not made by quantize().
TEST(SosFilterFixed, TheConfigCarriesTheUncheckedFormOfEachDesign) {
  static_assert(robots::lwr4::kFixedConfig.velocity_sums.fit && robots::lwr4::kFixedConfig.acceleration_sums.fit);
  Parameters<7> p = robots::lwr4::kDefaults;
  p.acceleration_filter.sections = 1;
  p.acceleration_filter.section_q29[0] = {INT32_MAX, INT32_MAX, INT32_MAX, INT32_MIN, INT32_MIN};
  const auto c = std::make_unique<Config<FixedArith, 7>>(quantize<FixedArith>(p));
  EXPECT_TRUE(c->velocity_sums.fit);
  EXPECT_FALSE(c->acceleration_sums.fit);
  EXPECT_FALSE((Config<FixedArith, 7>{}.velocity_sums.fit));
  const SosDesign& d = p.velocity_filter;
  ASSERT_GT(d.sections, 1);
  for (int i = 0; i < d.sections; ++i) {
    const SosSectionQ29& q = d.section_q29[i];
    const std::int32_t expected[5] = {q.b0, q.b1, q.b2, -q.a1, -q.a2};
    for (int k = 0; k < 5; ++k) EXPECT_EQ(c->velocity_sums.section[i][k], expected[k]) << i << " " << k;
  }
}

TYPED_TEST(Signals, CoulombViscousWithDeadBand) {
  using A = TypeParam;
  FrictionParameters p{.kind = FrictionKind::kCoulombViscous, .coulomb_plus = 0.4902, .coulomb_minus = -0.4939,
                       .viscous = 0.3, .deadband = 0.01};
  const auto f = quantize_friction<A>(p, kT);
  FrictionState<A> s;
  fx::Status st;
  const double tol = A::kIsFixed ? 4e-6 : 1e-15;
  for (double v : {-1.5, -0.02, -0.01, -0.005, 0.0, 0.005, 0.01, 0.0101, 0.7}) {
    const double expected = (v > 0.01 ? 0.4902 : (v < -0.01 ? -0.4939 : 0.0)) + 0.3 * v;
    EXPECT_NEAR(test::to_double<A>(friction_step(f, s, A::signal(v), st)), expected, tol) << v;
  }
  EXPECT_FALSE(st.saturated);
}

// Eq. 5.4 integrated by RK4 at 2 us steps (the bristle time constant s/(sigma0 |v|) is down
// to 50 us here) against the detector's implicit Euler at 1 ms, on a velocity sweep
// through zero with stiction.
TYPED_TEST(Signals, LuGreMatchesFineIntegrationOfEquation5_4) {
  using A = TypeParam;
  const FrictionParameters p{.kind = FrictionKind::kLuGre, .sigma0 = 1e4, .sigma1 = 30, .sigma2 = 0.4, .fc = 0.5,
                             .fs = 0.8, .alpha = 10};
  const auto f = quantize_friction<A>(p, kT);
  FrictionState<A> s;
  fx::Status st;
  const auto g = [&](double v) { return p.fc + (p.fs - p.fc) * std::exp(-p.alpha * std::abs(v)); };
  const auto zdot = [&](double z, double v) { return v - p.sigma0 * std::abs(v) * z / g(v); };
  const auto velocity = [](double t) { return 1.2 * std::sin(2 * M_PI * 0.5 * t); };
  double z = 0, worst = 0, worst_settled = 0, peak = 0;
  const int sub = 500;
  const double h = kT / sub;
  for (int k = 1; k <= 4000; ++k) {
    for (int i = 0; i < sub; ++i) {
      const double t = (k - 1) * kT + i * h;
      const double k1 = zdot(z, velocity(t)), k2 = zdot(z + h / 2 * k1, velocity(t + h / 2));
      const double k3 = zdot(z + h / 2 * k2, velocity(t + h / 2)), k4 = zdot(z + h * k3, velocity(t + h));
      z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    const double v = velocity(k * kT);
    const double ref = p.sigma1 * zdot(z, v) + p.sigma0 * z + p.sigma2 * v;
    const double est = test::to_double<A>(friction_step(f, s, A::signal(v), st));
    worst = std::max(worst, std::abs(est - ref));
    // Away from the reversals the bristles settle within a cycle: their time constant
    // s(v) / (sigma0 |v|) is under T/5 for |v| > 5 Fs / (sigma0 T) = 0.4 rad/s.
    if (std::abs(v) > 5 * p.fs / (p.sigma0 * kT)) worst_settled = std::max(worst_settled, std::abs(est - ref));
    peak = std::max(peak, std::abs(ref));
  }
  EXPECT_FALSE(st.saturated);
  EXPECT_GT(peak, p.fs) << "the sweep must reach the viscous range";
  // Settled: s(v) from the 33-point table by linear interpolation, within 1.2 % of
  // Fs - Fc (config.hpp), plus the damping term's one-step lag.
  EXPECT_LT(worst_settled, 0.012 * (p.fs - p.fc) + 2e-3);
  // At the reversals implicit Euler lags the bristle transient by up to one cycle.
  EXPECT_LT(worst, 0.25 * p.fs);
}

}  // namespace
}  // namespace tauguard::detector
