#include "tauguard/codegen/filters/butterworth.hpp"

#include <charconv>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tauguard::codegen::filters {

namespace {

using detector::SosDesign;
using detector::SosSection;
using detector::SosSectionQ29;

constexpr double kQ29One = static_cast<double>(std::int64_t{1} << detector::kSosCoefFrac);

// Shortest text that reads back as the same double, so a message names exactly the value
// that was passed (333.3333333333333, not 333.33333333333331 or 333.333).
std::string text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void check_arguments(int order, double cutoff_hz, double rate_hz) {
  if (order < kMinOrder || order > kMaxOrder)
    throw std::invalid_argument("Butterworth order = " + std::to_string(order) + " is outside 1.." +
                                std::to_string(kMaxOrder) + " (at most " + std::to_string(detector::kMaxSosSections) +
                                " sections)");
  if (!std::isfinite(rate_hz) || !(rate_hz > 0))
    throw std::invalid_argument("sample rate rate_hz = " + text(rate_hz) + " must be finite and > 0");
  // 0.5 * rate_hz is exact, so the Nyquist comparison has no rounding of its own.
  if (!std::isfinite(cutoff_hz) || !(cutoff_hz > 0) || !(cutoff_hz < 0.5 * rate_hz))
    throw std::invalid_argument("cutoff cutoff_hz = " + text(cutoff_hz) + " must satisfy 0 < cutoff_hz < rate_hz/2 = " +
                                text(0.5 * rate_hz));
}

// Unit-DC-gain section with the given real pole (first order) or pole pair (second order).
// The a's come from the pole; the gain g is then computed from the a's as stored, so that
// sum(b) = 1 + a1 + a2 holds for the doubles themselves and not only for the ideal values.
SosSection first_order_section(double pole) {
  SosSection s;
  s.a1 = -pole;
  s.a2 = 0;
  const double g = (1 + s.a1) / 2;  // numerator g (1 + z^-1): H(1) = 2 g / (1 + a1)
  s.b0 = g;
  s.b1 = g;
  s.b2 = 0;
  return s;
}

SosSection second_order_section(std::complex<double> pole) {
  SosSection s;
  // (1 - p z^-1)(1 - conj(p) z^-1) = 1 - 2 Re(p) z^-1 + |p|^2 z^-2
  s.a1 = -2 * pole.real();
  s.a2 = std::norm(pole);
  // For the slow poles of a low cutoff, 1 + a1 + a2 = |1 - p|^2 is a small difference of
  // terms near 1, 2 and 1; computing it from the stored a's (where each partial sum is then a
  // difference of numbers within a factor of two, hence exact) rather than from |1 - p|^2
  // keeps sum(b) / (1 + a1 + a2) at 1 to an ulp or two for the coefficients as stored.
  const double g = (1 + s.a1 + s.a2) / 4;  // numerator g (1 + z^-1)^2: H(1) = 4 g / (1 + a1 + a2)
  s.b0 = g;
  s.b1 = 2 * g;
  s.b2 = g;
  return s;
}

// Value of b0 + b1 w + b2 w^2 (or with the a's and a0 = 1) at w = e^{-i omega}.
std::complex<double> poly(double c0, double c1, double c2, std::complex<double> w) { return c0 + w * (c1 + w * c2); }

void check_design(const SosDesign& d) {
  if (d.sections < 0 || d.sections > detector::kMaxSosSections)
    throw std::invalid_argument("SosDesign.sections = " + std::to_string(d.sections) + " is outside 0.." +
                                std::to_string(detector::kMaxSosSections));
}

// Jury's conditions for 1 + a1 z^-1 + a2 z^-2: both roots strictly inside the unit circle.
bool strictly_stable(std::int64_t a1, std::int64_t a2, std::int64_t one) {
  return a2 < one && -a2 < one && (a1 < one + a2) && (-a1 < one + a2);
}

}  // namespace

std::vector<SosSection> butterworth_sections(int order, double cutoff_hz, double rate_hz) {
  check_arguments(order, cutoff_hz, rate_hz);
  // With the prewarped analog cutoff Omega = 2 fs tan(pi fc / fs), the analog pole
  // Omega s_k maps to z_k = (1 + Omega s_k / (2 fs)) / (1 - Omega s_k / (2 fs)), i.e.
  // z_k = (1 + K s_k) / (1 - K s_k) with K = tan(pi fc / fs); the 2 fs cancels.
  const double K = std::tan(std::numbers::pi * cutoff_hz / rate_hz);
  auto to_z = [K](std::complex<double> s) { return (1.0 + K * s) / (1.0 - K * s); };

  std::vector<SosSection> out;
  if (order % 2 == 1) {
    // The prototype's real pole s = -1 (k = (n + 1) / 2), set exactly rather than through
    // exp(i pi), whose imaginary part would be a rounding residue.
    out.push_back(first_order_section(to_z(std::complex<double>(-1, 0)).real()));
  }
  // Analog prototype poles s_k = exp(i pi (2k + n - 1) / (2n)), k = 1..n, on the left half
  // of the unit circle; k <= n/2 gives the upper half-plane member of each conjugate pair
  // (its partner is k' = n + 1 - k). Descending k runs from the pole nearest the negative
  // real axis (lowest Q, smallest digital radius) to the one nearest the imaginary axis.
  for (int k = order / 2; k >= 1; --k) {
    const double angle = std::numbers::pi * (2 * k + order - 1) / (2.0 * order);
    out.push_back(second_order_section(to_z(std::polar(1.0, angle))));
  }
  return out;
}

std::int32_t to_q29(double c) {
  if (!std::isfinite(c) || !(std::fabs(c) < 4))
    throw std::invalid_argument("coefficient " + text(c) + " does not fit Q29 (|c| < 4 required)");
  // c * 2^29 is exact (a power-of-two scaling), so std::round (halves away from zero) is
  // the only rounding. Just below 4 it can reach 2^31, which an int32 cannot hold.
  const double raw = std::round(c * kQ29One);
  if (!(raw < 2147483648.0) || !(raw > -2147483648.0))
    throw std::invalid_argument("coefficient " + text(c) + " rounds to 2^31 in Q29 (|c| < 4 - 2^-30 required)");
  return static_cast<std::int32_t>(raw);
}

SosSectionQ29 quantize_section_q29(const SosSection& s) {
  SosSectionQ29 q;
  q.a1 = to_q29(s.a1);
  q.a2 = to_q29(s.a2);
  q.b0 = to_q29(s.b0);
  q.b2 = to_q29(s.b2);
  to_q29(s.b1);  // the range check on the design value, with its message
  const std::int64_t b1 = (std::int64_t{1} << detector::kSosCoefFrac) + q.a1 + q.a2 - q.b0 - q.b2;
  if (b1 >= (std::int64_t{1} << 31) || b1 < -(std::int64_t{1} << 31) + 1)
    throw std::invalid_argument("coefficient b1 = " + text(s.b1) + " leaves Q29 after the DC-gain correction");
  q.b1 = static_cast<std::int32_t>(b1);
  return q;
}

SosDesign butterworth_design(int order, double cutoff_hz, double rate_hz) {
  const std::vector<SosSection> sections = butterworth_sections(order, cutoff_hz, rate_hz);
  SosDesign d;
  d.sections = static_cast<int>(sections.size());
  const std::int64_t one = std::int64_t{1} << detector::kSosCoefFrac;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    d.section[i] = sections[i];
    d.section_q29[i] = quantize_section_q29(sections[i]);
    if (!strictly_stable(d.section_q29[i].a1, d.section_q29[i].a2, one))
      throw std::invalid_argument("cutoff_hz = " + text(cutoff_hz) + " at rate_hz = " + text(rate_hz) +
                                  ": section " + std::to_string(i) +
                                  " is not stable once quantised to Q29 (cutoff too close to 0 or to rate_hz/2)");
  }
  return d;
}

std::complex<double> response_at(const SosDesign& d, double f_hz, double rate_hz) {
  check_design(d);
  if (!std::isfinite(rate_hz) || !(rate_hz > 0))
    throw std::invalid_argument("sample rate rate_hz = " + text(rate_hz) + " must be finite and > 0");
  if (!std::isfinite(f_hz)) throw std::invalid_argument("frequency f_hz = " + text(f_hz) + " must be finite");
  const std::complex<double> w = std::polar(1.0, -2 * std::numbers::pi * f_hz / rate_hz);
  std::complex<double> h = 1;
  for (int i = 0; i < d.sections; ++i) {
    const SosSection& s = d.section[i];
    h *= poly(s.b0, s.b1, s.b2, w) / poly(1, s.a1, s.a2, w);
  }
  return h;
}

double magnitude_at(const SosDesign& d, double f_hz, double rate_hz) { return std::abs(response_at(d, f_hz, rate_hz)); }

double dc_gain(const SosDesign& d) {
  check_design(d);
  double g = 1;
  for (int i = 0; i < d.sections; ++i) {
    const SosSection& s = d.section[i];
    g *= (s.b0 + s.b1 + s.b2) / (1 + s.a1 + s.a2);
  }
  return g;
}

double dc_gain_q29(const SosDesign& d) {
  check_design(d);
  double g = 1;
  for (int i = 0; i < d.sections; ++i) {
    const SosSectionQ29& s = d.section_q29[i];
    // Integer sums are exact (|raw| < 2^31, sums < 2^33) and exactly representable as doubles.
    const std::int64_t num = std::int64_t{s.b0} + s.b1 + s.b2;
    const std::int64_t den = (std::int64_t{1} << detector::kSosCoefFrac) + s.a1 + s.a2;
    g *= static_cast<double>(num) / static_cast<double>(den);
  }
  return g;
}

double group_delay_at_dc(const SosDesign& d) {
  check_design(d);
  double tau = 0;
  for (int i = 0; i < d.sections; ++i) {
    const SosSection& s = d.section[i];
    tau += (s.b1 + 2 * s.b2) / (s.b0 + s.b1 + s.b2) - (s.a1 + 2 * s.a2) / (1 + s.a1 + s.a2);
  }
  return tau;
}

double group_delay_at_dc_q29(const SosDesign& d) {
  check_design(d);
  double tau = 0;
  for (int i = 0; i < d.sections; ++i) {
    const SosSectionQ29& s = d.section_q29[i];
    const std::int64_t one = std::int64_t{1} << detector::kSosCoefFrac;
    const double num_sum = static_cast<double>(std::int64_t{s.b0} + s.b1 + s.b2);
    const double num_moment = static_cast<double>(std::int64_t{s.b1} + 2 * std::int64_t{s.b2});
    const double den_sum = static_cast<double>(one + s.a1 + s.a2);
    const double den_moment = static_cast<double>(std::int64_t{s.a1} + 2 * std::int64_t{s.a2});
    tau += num_moment / num_sum - den_moment / den_sum;
  }
  return tau;
}

std::string sos_design_initializer(const detector::SosDesign& d, std::string (*number)(double), const std::string& indent) {
  std::string o = "{\n" + indent + "    .sections = " + std::to_string(d.sections) + ",\n" + indent + "    .section =\n" + indent +
                  "        {\n";
  for (int i = 0; i < d.sections; ++i) {
    const auto& s = d.section[i];
    o += indent + "            {.b0 = " + number(s.b0) + ", .b1 = " + number(s.b1) + ", .b2 = " + number(s.b2) +
         ", .a1 = " + number(s.a1) + ", .a2 = " + number(s.a2) + "},\n";
  }
  o += indent + "        },\n" + indent + "    .section_q29 =\n" + indent + "        {\n";
  for (int i = 0; i < d.sections; ++i) {
    const auto& s = d.section_q29[i];
    o += indent + "            {.b0 = " + std::to_string(s.b0) + ", .b1 = " + std::to_string(s.b1) + ", .b2 = " +
         std::to_string(s.b2) + ", .a1 = " + std::to_string(s.a1) + ", .a2 = " + std::to_string(s.a2) + "},\n";
  }
  return o + indent + "        },\n" + indent + "}";
}

}  // namespace tauguard::codegen::filters
