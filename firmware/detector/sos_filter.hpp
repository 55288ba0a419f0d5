// The run-time cascade of second-order sections (design: sos_filter_design.hpp), one filter
// state per joint signal. Direct form I, so that the state is the filter's own past inputs
// and outputs and no internal node can overflow unseen.
//
// Fixed point: inputs and outputs are Q20 signals; the section histories are kept G guard
// bits finer, in Q(20+G) on int32 (G = 4 for velocities: range +-128 rad/s, resolution
// 6e-8 rad/s), because the rounding error of a low-cutoff section is amplified by its
// poles near z = 1. Each section sums its five products exactly in int64 (Q29 coefficients
// times Q(20+G) values) with overflow-checked additions, then rounds once.
#pragma once

#include <cstdint>

#include "detector/arith.hpp"
#include "detector/sos_filter_design.hpp"

namespace tauguard::detector {

template <class Arith, int GuardBits>
struct SosFilter;

template <int GuardBits>
struct SosFilter<FixedArith, GuardBits> {
  static constexpr int kFrac = FixedArith::kSignalFrac + GuardBits;
  struct History {
    std::int32_t x1 = 0, x2 = 0, y1 = 0, y2 = 0;
  };
  History h[kMaxSosSections] = {};

  static constexpr std::int64_t add_checked(std::int64_t a, std::int64_t b, fx::Status& st) {
    std::int64_t s = 0;
    if (__builtin_add_overflow(a, b, &s)) {
      st.saturated = true;
      return a > 0 ? INT64_MAX : INT64_MIN;
    }
    return s;
  }

  // Sets every history to the steady state of a constant input x (DC gain 1 per section).
  constexpr void reset(FixedArith::Signal x, fx::Status& st) {
    const std::int32_t v = fx::rescale_dyn(x.raw, FixedArith::kSignalFrac, kFrac, st);
    for (auto& s : h) s = {v, v, v, v};
  }

  constexpr FixedArith::Signal step(const SosDesign& d, FixedArith::Signal in, fx::Status& st) {
    std::int32_t x = fx::rescale_dyn(in.raw, FixedArith::kSignalFrac, kFrac, st);
    for (int i = 0; i < d.sections && i < kMaxSosSections; ++i) {
      const SosSectionQ29& c = d.section_q29[i];
      History& s = h[i];
      std::int64_t acc = static_cast<std::int64_t>(c.b0) * x;
      acc = add_checked(acc, static_cast<std::int64_t>(c.b1) * s.x1, st);
      acc = add_checked(acc, static_cast<std::int64_t>(c.b2) * s.x2, st);
      acc = add_checked(acc, -static_cast<std::int64_t>(c.a1) * s.y1, st);
      acc = add_checked(acc, -static_cast<std::int64_t>(c.a2) * s.y2, st);
      const std::int32_t y = fx::saturate(fx::round_shift(acc, kSosCoefFrac), st);
      s.x2 = s.x1;
      s.x1 = x;
      s.y2 = s.y1;
      s.y1 = y;
      x = y;
    }
    return {fx::rescale_dyn(x, kFrac, FixedArith::kSignalFrac, st)};
  }
};

template <int GuardBits>
struct SosFilter<DoubleArith, GuardBits> {
  struct History {
    double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
  };
  History h[kMaxSosSections] = {};

  constexpr void reset(double x, fx::Status&) {
    for (auto& s : h) s = {x, x, x, x};
  }

  constexpr double step(const SosDesign& d, double in, fx::Status&) {
    double x = in;
    for (int i = 0; i < d.sections && i < kMaxSosSections; ++i) {
      const SosSection& c = d.section[i];
      History& s = h[i];
      const double y = c.b0 * x + c.b1 * s.x1 + c.b2 * s.x2 - c.a1 * s.y1 - c.a2 * s.y2;
      s.x2 = s.x1;
      s.x1 = x;
      s.y2 = s.y1;
      s.y1 = y;
      x = y;
    }
    return x;
  }
};

}  // namespace tauguard::detector
