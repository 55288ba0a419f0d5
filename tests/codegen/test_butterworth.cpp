// The Butterworth design of the detector's velocity and acceleration filters
// (codegen/filters): the defining magnitude response, closed forms for orders 1 and 2, the
// cascade against the full transfer function, stability, the group delay, the Q29 twins,
// the shipped constants and argument checking. The suite is lower-case so that
// `ctest -R butterworth` (ctest's -R is case-sensitive) selects it.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tauguard/codegen/filters/butterworth.hpp"
#include "tauguard/firmware/generated/filters/butterworth5_20hz_1khz.hpp"
#include "tauguard/firmware/generated/filters/butterworth5_20hz_333hz.hpp"

using namespace tauguard;
using codegen::filters::butterworth_design;
using detector::SosDesign;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kQ29 = 536870912.0;  // 2^29

struct Case {
  int order;
  double fc, fs;
};

// Every order, at the shipped ratios, a mid-band cutoff and one near Nyquist.
std::vector<Case> cases() {
  std::vector<Case> out;
  for (int n = 1; n <= 8; ++n)
    for (auto [fc, fs] : {std::pair{20.0, 1000.0}, {20.0, 1000.0 / 3.0}, {100.0, 1000.0}, {3000.0, 8000.0}})
      out.push_back({n, fc, fs});
  return out;
}

std::string label(const Case& c) {
  return "order " + std::to_string(c.order) + ", fc " + std::to_string(c.fc) + ", fs " + std::to_string(c.fs);
}

// The defining property of a bilinear Butterworth: |H|^2 = 1 / (1 + (tan(pi f/fs)/tan(pi fc/fs))^(2n)).
double ideal_magnitude(const Case& c, double f) {
  const double r = std::tan(kPi * f / c.fs) / std::tan(kPi * c.fc / c.fs);
  return 1 / std::sqrt(1 + std::pow(r, 2 * c.order));
}

// Runs the cascade section by section, as the firmware does (direct form I per section).
std::vector<double> cascade_impulse_response(const SosDesign& d, int length) {
  std::vector<double> x(length, 0.0);
  x[0] = 1;
  for (int s = 0; s < d.sections; ++s) {
    const auto& c = d.section[s];
    std::vector<double> y(length, 0.0);
    for (int k = 0; k < length; ++k) {
      auto at = [](const std::vector<double>& v, int i) { return i >= 0 ? v[i] : 0.0; };
      y[k] = c.b0 * x[k] + c.b1 * at(x, k - 1) + c.b2 * at(x, k - 2) - c.a1 * at(y, k - 1) - c.a2 * at(y, k - 2);
    }
    x = std::move(y);
  }
  return x;
}

// The reference side works in long double: a direct form of order 7 or 8 with its poles
// clustered near z = 1 amplifies coefficient rounding by ~1e7 (the reason the firmware runs
// sections), which in double would blur the comparison to ~1e-9 of the peak.
using Poly = std::vector<long double>;

Poly multiply(const Poly& p, const Poly& q) {
  Poly r(p.size() + q.size() - 1, 0.0L);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
  return r;
}

// The whole transfer function B(z)/A(z) in one direct form of order n.
std::vector<double> direct_form_impulse_response(const Poly& b, const Poly& a, int length) {
  std::vector<long double> y(length, 0.0L);
  for (int k = 0; k < length; ++k) {
    long double acc = k < static_cast<int>(b.size()) ? b[k] : 0.0L;  // x = delta: only x[0] = 1
    for (std::size_t i = 1; i < a.size(); ++i)
      if (k >= static_cast<int>(i)) acc -= a[i] * y[k - i];
    y[k] = acc / a[0];
  }
  return std::vector<double>(y.begin(), y.end());
}

// Roots of z^2 + a1 z + a2 (the poles of 1 + a1 z^-1 + a2 z^-2).
std::vector<std::complex<double>> section_poles(double a1, double a2) {
  if (a2 == 0) return {std::complex<double>(-a1, 0)};
  const std::complex<double> disc = std::sqrt(std::complex<double>(a1 * a1 - 4 * a2, 0));
  return {(-a1 + disc) / 2.0, (-a1 - disc) / 2.0};
}

double max_pole_radius(double a1, double a2) {
  double r = 0;
  for (auto p : section_poles(a1, a2)) r = std::max(r, std::abs(p));
  return r;
}

std::string message_of(int order, double fc, double fs) {
  try {
    butterworth_design(order, fc, fs);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST(butterworth, UnitGainAtDcAndHalfPowerAtTheCutoff) {
  for (const Case& c : cases()) {
    const SosDesign d = butterworth_design(c.order, c.fc, c.fs);
    EXPECT_NEAR(codegen::filters::magnitude_at(d, 0, c.fs), 1.0, 1e-12) << label(c);
    EXPECT_NEAR(codegen::filters::dc_gain(d), 1.0, 1e-12) << label(c);
    EXPECT_NEAR(codegen::filters::magnitude_at(d, c.fc, c.fs), 1 / std::sqrt(2.0), 1e-9) << label(c);
  }
}

TEST(butterworth, MagnitudeIsTheBilinearButterworthResponse) {
  for (const Case& c : cases()) {
    const SosDesign d = butterworth_design(c.order, c.fc, c.fs);
    for (int i = 0; i < 200; ++i) {
      const double f = 0.5 * c.fs * i / 200.0;
      const double want = ideal_magnitude(c, f);
      EXPECT_NEAR(codegen::filters::magnitude_at(d, f, c.fs), want, 1e-9 * want + 1e-15) << label(c) << ", f " << f;
    }
  }
}

TEST(butterworth, MagnitudeDecreasesMonotonicallyToNyquist) {
  for (const Case& c : cases()) {
    const SosDesign d = butterworth_design(c.order, c.fc, c.fs);
    double previous = codegen::filters::magnitude_at(d, 0, c.fs);
    for (int i = 1; i <= 1000; ++i) {
      const double f = 0.5 * c.fs * i / 1000.0;
      const double m = codegen::filters::magnitude_at(d, f, c.fs);
      // Never increasing by more than rounding (the slow sections' |B|/|A| near DC are ratios
      // of numbers ~0.01, each good to ~1e-14); and strictly decreasing wherever the ideal
      // response falls by more than that (maximal flatness keeps 1 - |H| below an ulp near
      // DC, and the zeros leave only rounding noise near Nyquist).
      EXPECT_LE(m, previous + 1e-13) << label(c) << ", f " << f;
      const double f_previous = 0.5 * c.fs * (i - 1) / 1000.0;
      if (ideal_magnitude(c, f_previous) - ideal_magnitude(c, f) > 1e-12) {
        EXPECT_LT(m, previous) << label(c) << ", f " << f;
      }
      previous = m;
    }
    EXPECT_LT(codegen::filters::magnitude_at(d, 0.5 * c.fs, c.fs), 1e-12) << label(c);
  }
}

TEST(butterworth, SectionsAreConjugatePairsWithAFirstOrderSectionForOddOrders) {
  for (const Case& c : cases()) {
    const SosDesign d = butterworth_design(c.order, c.fc, c.fs);
    ASSERT_EQ(d.sections, (c.order + 1) / 2) << label(c);
    double previous_radius = 0;
    for (int s = 0; s < d.sections; ++s) {
      const auto& sec = d.section[s];
      const bool first_order = c.order % 2 == 1 && s == 0;
      if (first_order) {
        EXPECT_EQ(sec.b2, 0.0);
        EXPECT_EQ(sec.a2, 0.0);
        EXPECT_EQ(sec.b0, sec.b1);  // zero at z = -1
      } else {
        // A complex-conjugate pair: negative discriminant; the double zero at z = -1.
        EXPECT_LT(sec.a1 * sec.a1 - 4 * sec.a2, 0) << label(c) << ", section " << s;
        EXPECT_EQ(sec.b1, 2 * sec.b0);
        EXPECT_EQ(sec.b2, sec.b0);
      }
      // Every pole strictly inside the unit circle, the double and the Q29 coefficients.
      const double r = max_pole_radius(sec.a1, sec.a2);
      EXPECT_LT(r, 1.0) << label(c) << ", section " << s;
      const auto& q = d.section_q29[s];
      EXPECT_LT(max_pole_radius(q.a1 / kQ29, q.a2 / kQ29), 1.0) << label(c) << ", Q29 section " << s;
      // Increasing radius: the most resonant section comes last.
      EXPECT_GE(r, previous_radius) << label(c) << ", section " << s;
      previous_radius = r;
    }
    // Sections past `sections` stay the pass-through default.
    for (int s = d.sections; s < detector::kMaxSosSections; ++s) {
      EXPECT_EQ(d.section[s].b0, 1.0);
      EXPECT_EQ(d.section[s].a1, 0.0);
      EXPECT_EQ(d.section_q29[s].b0, 1 << 29);
    }
  }
}

TEST(butterworth, PolesAreTheBilinearImagesOfTheAnalogPrototype) {
  // The analog poles Omega exp(i theta_k) map to z = (1 + K e^{i theta})/(1 - K e^{i theta}).
  // Collect them all and compare with the sections' poles as a set.
  for (const Case& c : cases()) {
    const SosDesign d = butterworth_design(c.order, c.fc, c.fs);
    const double K = std::tan(kPi * c.fc / c.fs);
    std::vector<std::complex<double>> got;
    for (int s = 0; s < d.sections; ++s)
      for (auto p : section_poles(d.section[s].a1, d.section[s].a2)) got.push_back(p);
    ASSERT_EQ(static_cast<int>(got.size()), c.order) << label(c);
    for (int k = 0; k < c.order; ++k) {
      const std::complex<double> s = std::polar(1.0, kPi / 2 + kPi * (2 * k + 1) / (2.0 * c.order));
      const std::complex<double> want = (1.0 + K * s) / (1.0 - K * s);
      double nearest = 1e300;
      for (auto p : got) nearest = std::min(nearest, std::abs(p - want));
      // Conjugate pairs near z = 1 are ill-conditioned roots: 1e-7 still separates them.
      EXPECT_LT(nearest, 1e-7) << label(c) << ", pole " << k;
    }
  }
}

TEST(butterworth, FirstAndSecondOrderMatchTheClosedForms) {
  for (auto [fc, fs] : {std::pair{20.0, 1000.0}, {50.0, 333.3333333333333}, {2000.0, 8000.0}, {3900.0, 8000.0}}) {
    const double K = std::tan(kPi * fc / fs);
    {
      // The bilinear image of Omega / (s + Omega): b0 = b1 = K/(1+K), a1 = (K-1)/(K+1).
      const auto s = butterworth_design(1, fc, fs).section[0];
      EXPECT_NEAR(s.b0, K / (1 + K), 1e-15);
      EXPECT_NEAR(s.b1, K / (1 + K), 1e-15);
      EXPECT_NEAR(s.a1, (K - 1) / (K + 1), 1e-15);
    }
    {
      // The bilinear image of Omega^2 / (s^2 + sqrt2 Omega s + Omega^2).
      const double den = 1 + std::sqrt(2.0) * K + K * K;
      const auto s = butterworth_design(2, fc, fs).section[0];
      EXPECT_NEAR(s.b0, K * K / den, 1e-15) << fc << " " << fs;
      EXPECT_NEAR(s.b1, 2 * K * K / den, 1e-15);
      EXPECT_NEAR(s.b2, K * K / den, 1e-15);
      EXPECT_NEAR(s.a1, 2 * (K * K - 1) / den, 1e-15);
      EXPECT_NEAR(s.a2, (1 - std::sqrt(2.0) * K + K * K) / den, 1e-15);
    }
  }
}

TEST(butterworth, CascadeImpulseResponseIsTheFullTransferFunctions) {
  for (const Case& c : cases()) {
    const SosDesign d = butterworth_design(c.order, c.fc, c.fs);
    Poly b = {1.0L}, a = {1.0L};
    for (int s = 0; s < d.sections; ++s) {
      const auto& sec = d.section[s];
      const bool second = sec.a2 != 0 || sec.b2 != 0;
      b = multiply(b, second ? Poly{sec.b0, sec.b1, sec.b2} : Poly{sec.b0, sec.b1});
      a = multiply(a, second ? Poly{1.0L, sec.a1, sec.a2} : Poly{1.0L, sec.a1});
    }
    ASSERT_EQ(static_cast<int>(a.size()), c.order + 1) << label(c);
    ASSERT_EQ(static_cast<int>(b.size()), c.order + 1) << label(c);
    // The full numerator is g (1 + z^-1)^n: binomial coefficients times b[0].
    double binomial = 1;
    for (int k = 0; k <= c.order; ++k) {
      EXPECT_NEAR(b[k], b[0] * binomial, 1e-14 * b[0] * binomial) << label(c) << ", b[" << k << "]";
      binomial = binomial * (c.order - k) / (k + 1);
    }
    const int length = 600;
    const auto h_cascade = cascade_impulse_response(d, length);
    const auto h_direct = direct_form_impulse_response(b, a, length);
    double peak = 0;
    for (double v : h_cascade) peak = std::max(peak, std::fabs(v));
    ASSERT_GT(peak, 0) << label(c);
    for (int k = 0; k < length; ++k)
      ASSERT_NEAR(h_cascade[k], h_direct[k], 1e-9 * peak) << label(c) << ", sample " << k;
  }
}

TEST(butterworth, GroupDelayAtDcIsTheImpulseResponseCentroidAndTheWarpedAnalogDelay) {
  for (const Case& c : cases()) {
    const SosDesign d = butterworth_design(c.order, c.fc, c.fs);
    const double tau = codegen::filters::group_delay_at_dc(d);
    // Bilinear: d(omega_analog)/d(omega) = fs at DC, so the digital delay is the analog
    // prototype's, sum(-Re s_k) / Omega = 1 / (Omega sin(pi/2n)), times fs samples.
    const double K = std::tan(kPi * c.fc / c.fs);
    EXPECT_NEAR(tau, 1 / (2 * K * std::sin(kPi / (2 * c.order))), 1e-9 * tau) << label(c);
    // The first moment of the impulse response (long enough to have decayed to nothing).
    const auto h = cascade_impulse_response(d, 20000);
    double sum = 0, moment = 0;
    for (std::size_t k = 0; k < h.size(); ++k) {
      sum += h[k];
      moment += static_cast<double>(k) * h[k];
    }
    EXPECT_NEAR(moment / sum, tau, 1e-8 * tau) << label(c);
    // The quantised cascade lags by the same amount to well below a sample.
    EXPECT_NEAR(codegen::filters::group_delay_at_dc_q29(d), tau, 1e-4) << label(c);
  }
}

TEST(butterworth, ShippedDelays) {
  // 5th order, 20 Hz: ~25.7 ms at 1 kHz, ~25.4 ms (8.48 cycles) at 3 ms.
  EXPECT_NEAR(codegen::filters::group_delay_at_dc(generated::filters::kButterworth5_20Hz1Khz), 25.7179, 1e-4);
  EXPECT_NEAR(codegen::filters::group_delay_at_dc(generated::filters::kButterworth5_20Hz333Hz), 8.48203, 1e-5);
}

TEST(butterworth, Q29IsRoundToNearestWithTheResidualInB1) {
  for (const Case& c : cases()) {
    const SosDesign d = butterworth_design(c.order, c.fc, c.fs);
    for (int s = 0; s < d.sections; ++s) {
      const auto& x = d.section[s];
      const auto& q = d.section_q29[s];
      EXPECT_EQ(q.b0, std::lround(x.b0 * kQ29)) << label(c);
      EXPECT_EQ(q.b2, std::lround(x.b2 * kQ29)) << label(c);
      EXPECT_EQ(q.a1, std::lround(x.a1 * kQ29)) << label(c);
      EXPECT_EQ(q.a2, std::lround(x.a2 * kQ29)) << label(c);
      EXPECT_LE(std::labs(q.b1 - std::lround(x.b1 * kQ29)), 2) << label(c);
      EXPECT_EQ(std::int64_t{q.b0} + q.b1 + q.b2, (std::int64_t{1} << 29) + q.a1 + q.a2) << label(c);
    }
    EXPECT_NEAR(codegen::filters::dc_gain_q29(d), 1.0, 1e-12) << label(c);
  }
}

TEST(butterworth, PlainRoundingWouldMissTheDcGainAt1kHz) {
  // Why b1 absorbs the residual: rounding every coefficient of the 1 kHz design misses unit
  // DC gain by more than the 1e-7 the velocity estimate is allowed.
  SosDesign d = butterworth_design(5, 20, 1000);
  for (int s = 0; s < d.sections; ++s) d.section_q29[s].b1 = static_cast<std::int32_t>(std::lround(d.section[s].b1 * kQ29));
  EXPECT_GT(std::fabs(codegen::filters::dc_gain_q29(d) - 1), 1e-7);
}

TEST(butterworth, ShippedConstantsAreTheDesignsWithUnitQ29DcGain) {
  struct Shipped {
    const SosDesign& constant;
    double fs;
  };
  for (const Shipped& s : {Shipped{generated::filters::kButterworth5_20Hz1Khz, 1000.0},
                           Shipped{generated::filters::kButterworth5_20Hz333Hz, 333.3333333333333}}) {
    EXPECT_NEAR(codegen::filters::dc_gain_q29(s.constant), 1.0, 1e-7) << s.fs;
    EXPECT_NEAR(codegen::filters::dc_gain(s.constant), 1.0, 1e-12) << s.fs;
    EXPECT_NEAR(codegen::filters::magnitude_at(s.constant, 20, s.fs), 1 / std::sqrt(2.0), 1e-9) << s.fs;
    const SosDesign d = butterworth_design(5, 20, s.fs);
    ASSERT_EQ(s.constant.sections, d.sections);
    for (int k = 0; k < d.sections; ++k) {
      // 17 significant digits read back bit-exactly.
      EXPECT_EQ(s.constant.section[k].b0, d.section[k].b0);
      EXPECT_EQ(s.constant.section[k].b1, d.section[k].b1);
      EXPECT_EQ(s.constant.section[k].b2, d.section[k].b2);
      EXPECT_EQ(s.constant.section[k].a1, d.section[k].a1);
      EXPECT_EQ(s.constant.section[k].a2, d.section[k].a2);
      EXPECT_EQ(s.constant.section_q29[k].b0, d.section_q29[k].b0);
      EXPECT_EQ(s.constant.section_q29[k].b1, d.section_q29[k].b1);
      EXPECT_EQ(s.constant.section_q29[k].b2, d.section_q29[k].b2);
      EXPECT_EQ(s.constant.section_q29[k].a1, d.section_q29[k].a1);
      EXPECT_EQ(s.constant.section_q29[k].a2, d.section_q29[k].a2);
    }
  }
}

TEST(butterworth, BadArgumentsNameTheValue) {
  EXPECT_NE(message_of(0, 20, 1000).find("order = 0"), std::string::npos);
  EXPECT_NE(message_of(9, 20, 1000).find("order = 9"), std::string::npos);
  EXPECT_NE(message_of(5, 500, 1000).find("cutoff_hz = 500"), std::string::npos);
  EXPECT_NE(message_of(5, 600, 1000).find("cutoff_hz = 600"), std::string::npos);
  EXPECT_NE(message_of(5, 0, 1000).find("cutoff_hz = 0"), std::string::npos);
  EXPECT_NE(message_of(5, -20, 1000).find("cutoff_hz = -20"), std::string::npos);
  EXPECT_NE(message_of(5, std::nan(""), 1000).find("cutoff_hz = nan"), std::string::npos);
  EXPECT_NE(message_of(5, 20, 0).find("rate_hz = 0"), std::string::npos);
  EXPECT_NE(message_of(5, 20, -1000).find("rate_hz = -1000"), std::string::npos);
  EXPECT_NE(message_of(5, 20, INFINITY).find("rate_hz = inf"), std::string::npos);
  // Well inside the limits is accepted; at the very edges Q29 cannot resolve the poles'
  // distance from the unit circle, and the design says so.
  EXPECT_EQ(butterworth_design(8, 495, 1000).sections, 4);
  EXPECT_EQ(butterworth_design(1, 1e-3, 1000).sections, 1);
  EXPECT_NE(message_of(8, std::nextafter(500.0, 0.0), 1000).find("cutoff_hz = 499.99999999999994"), std::string::npos);
  EXPECT_NE(message_of(8, 1e-9, 1000).find("not stable once quantised to Q29"), std::string::npos);
}

TEST(butterworth, Q29RejectsCoefficientsOutsideItsRange) {
  EXPECT_EQ(codegen::filters::to_q29(1.0), 1 << 29);
  EXPECT_EQ(codegen::filters::to_q29(-3.5), -1879048192);
  EXPECT_EQ(codegen::filters::to_q29(0.75 / kQ29), 1);  // round to nearest, not truncate
  EXPECT_EQ(codegen::filters::to_q29(-0.75 / kQ29), -1);
  const std::pair<double, const char*> rejected[] = {
      {4.0, "coefficient 4 "}, {-4.0, "coefficient -4 "}, {5.25, "coefficient 5.25 "},
      {std::nextafter(4.0, 0.0), "coefficient 3.9999999999999996 "},  // rounds to 2^31
      {INFINITY, "coefficient inf "}};
  for (const auto& [c, text] : rejected) {
    try {
      codegen::filters::to_q29(c);
      ADD_FAILURE() << c << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  }
}
