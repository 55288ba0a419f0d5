// A low-pass filter as a cascade of second-order sections (biquads), the form in which the
// velocity and acceleration filters reach the detector. Designed offline (for example the
// 5th-order Butterworth of the thesis's Chapter 3: codegen/filters, tool tauguard-filter)
// and emitted as constants; a first-order section has b2 = a2 = 0.
//
// Section s computes  y[k] = b0 x[k] + b1 x[k-1] + b2 x[k-2] - a1 y[k-1] - a2 y[k-2]
// (a0 = 1). The fixed-point build stores every coefficient in Q29 (|c| < 4: stable sections
// have |a1| < 2, |a2| < 1), rounded to nearest except b1, which the designer
// (codegen/filters) sets so that each section's quantised DC gain is exactly 1 (at most
// 2 LSB from round(b1 * 2^29)): the velocity estimate must have no gain error at rest.
#pragma once

#include <cstdint>

namespace tauguard::detector {

inline constexpr int kMaxSosSections = 4;  // filters up to order 8
inline constexpr int kSosCoefFrac = 29;

struct SosSection {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

struct SosSectionQ29 {
  std::int32_t b0 = 1 << kSosCoefFrac, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

// The design in both forms; sections beyond `sections` are unused. An empty design
// (sections == 0) passes its input through.
struct SosDesign {
  int sections = 0;
  SosSection section[kMaxSosSections] = {};
  SosSectionQ29 section_q29[kMaxSosSections] = {};
};

// Whether no partial sum of a fixed-point section can leave int64: when its coefficients'
// magnitudes add up to less than 2^32 raw (8 in Q29), |sum c_i v_i| <= sum |c_i| 2^31 < 2^63
// for int32 values. A stable low-pass section has |a1| < 2, |a2| < 1 and b0 + b1 + b2 = 1 +
// a1 + a2 <= 4, so every Butterworth low-pass qualifies. It also asks that no a is INT32_MIN
// (-4 in Q29, no stable section), so that the unchecked sums may add -a1 and -a2.
constexpr bool sos_sums_fit_int64(const SosDesign& d) {
  for (int i = 0; i < d.sections && i < kMaxSosSections; ++i) {
    const SosSectionQ29& c = d.section_q29[i];
    if (c.a1 == INT32_MIN || c.a2 == INT32_MIN) return false;
    const auto mag = [](std::int32_t v) { return v < 0 ? -static_cast<std::int64_t>(v) : static_cast<std::int64_t>(v); };
    if (mag(c.b0) + mag(c.b1) + mag(c.b2) + mag(c.a1) + mag(c.a2) >= (std::int64_t{1} << 32)) return false;
  }
  return true;
}

// The fixed-point sections as the unchecked sums use them: b0, b1, b2, -a1, -a2 of
// section_q29 (every term added, one multiply-accumulate each), and whether they may be
// used (sos_sums_fit_int64: then -a1 and -a2 exist in int32). The detector's Config carries
// one per filter, made once by quantize(); `fit` is false in one made otherwise, and the
// filter then sums with its checks from the design's own section_q29.
struct SosUncheckedSums {
  bool fit = false;
  std::int32_t section[kMaxSosSections][5] = {};
};

constexpr SosUncheckedSums sos_unchecked_sums(const SosDesign& d) {
  SosUncheckedSums u;
  u.fit = sos_sums_fit_int64(d);
  if (!u.fit) return u;
  for (int i = 0; i < d.sections && i < kMaxSosSections; ++i) {
    const SosSectionQ29& c = d.section_q29[i];
    u.section[i][0] = c.b0;
    u.section[i][1] = c.b1;
    u.section[i][2] = c.b2;
    u.section[i][3] = -c.a1;
    u.section[i][4] = -c.a2;
  }
  return u;
}

}  // namespace tauguard::detector
