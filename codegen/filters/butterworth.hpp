// Offline design of the detector's velocity and acceleration low-pass filters: digital
// Butterworth low-passes by the bilinear transform with the cutoff prewarped, as a cascade
// of second-order sections in the firmware's form (firmware/detector/sos_filter_design.hpp),
// with Q29 twins of every coefficient. docs/filters.md describes the method and the
// shipped designs; the tauguard-filter tool emits them as constants.
#pragma once

#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include "tauguard/firmware/detector/sos_filter_design.hpp"

namespace tauguard::codegen::filters {

inline constexpr int kMinOrder = 1;
inline constexpr int kMaxOrder = 2 * detector::kMaxSosSections;  // 8

// The double-precision sections of an order-`order` Butterworth low-pass with its -3 dB
// point at `cutoff_hz` for samples taken at `rate_hz`. The analog prototype poles are mapped
// by the bilinear transform after prewarping, so |H| is exactly 1/sqrt(2) at the cutoff.
// Conjugate poles share a section; an odd order adds one first-order section (b2 = a2 = 0),
// which comes first. Sections are ordered by increasing pole radius (increasing Q), so the
// resonant section runs last, on a signal the others have already attenuated near its peak.
// The numerator of every section is the bilinear image of the analog zeros at infinity,
// g (1 + z^-1)^m, with g chosen from the stored a1, a2 so that each section, and hence the
// cascade, has unit DC gain. Throws std::invalid_argument naming the offending value unless
// 1 <= order <= 8, rate_hz > 0 and 0 < cutoff_hz < rate_hz / 2 (all finite).
std::vector<detector::SosSection> butterworth_sections(int order, double cutoff_hz, double rate_hz);

// round(c * 2^29); std::invalid_argument naming c unless |c| < 4 (the Q29 range of an int32).
std::int32_t to_q29(double c);

// The section in Q29. a1, a2, b0 and b2 are rounded to nearest; b1 then absorbs the
// rounding residual, b1 = (2^29 + a1 + a2) - b0 - b2 in raw units, so the quantised section
// keeps exactly unit DC gain. Plain rounding of every coefficient would leave a DC error of
// up to a few LSB over 2^29 (1 + a1 + a2), which for slow sections (1 + a1 + a2 ~ 0.015 at
// 20 Hz / 1 kHz) is ~1e-7 per section: a bias of the velocity estimate that no threshold
// accounts for. The raw b1 differs from round(b1 * 2^29) by at most 2 LSB.
detector::SosSectionQ29 quantize_section_q29(const detector::SosSection& s);

// butterworth_sections() with the Q29 twins. Also throws std::invalid_argument when a
// quantised section would not be strictly stable (a cutoff so close to 0 or to rate_hz/2
// that Q29 cannot resolve the poles' distance from the unit circle).
detector::SosDesign butterworth_design(int order, double cutoff_hz, double rate_hz);

// H(e^{i 2 pi f / rate}) of the double-precision cascade, and its magnitude.
std::complex<double> response_at(const detector::SosDesign& d, double f_hz, double rate_hz);
double magnitude_at(const detector::SosDesign& d, double f_hz, double rate_hz);

// H(1) of the double-precision cascade, and of the Q29 cascade computed exactly from the
// integer coefficient sums (one rounding per section).
double dc_gain(const detector::SosDesign& d);
double dc_gain_q29(const detector::SosDesign& d);

// The group delay at DC, -d(phase)/d(omega) at omega = 0, in samples: for each section
// sum(k b_k)/sum(b_k) - sum(k a_k)/sum(a_k) (a_0 = 1), summed over the cascade. It equals
// the first moment of the impulse response, sum(k h[k]) / sum(h[k]): the lag with which
// the filtered velocity follows a slowly varying one, on which the thesis's B_Q bound
// depends.
double group_delay_at_dc(const detector::SosDesign& d);
double group_delay_at_dc_q29(const detector::SosDesign& d);

// The design as a C++ designated initializer of detector::SosDesign ("{\n    .sections = 3, ..."),
// each line after the first starting with `indent`, doubles written by `number` (a form
// that reads back to the same double): what tauguard-filter's headers and tauguard-gen's
// detector headers hold.
std::string sos_design_initializer(const detector::SosDesign& d, std::string (*number)(double), const std::string& indent);

}  // namespace tauguard::codegen::filters
