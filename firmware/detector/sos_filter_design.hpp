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

}  // namespace tauguard::detector
