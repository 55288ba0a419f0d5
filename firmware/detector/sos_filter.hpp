// The run-time cascade of second-order sections (design: sos_filter_design.hpp), one filter
// state per joint signal. Direct form I, so that the state is the filter's own past inputs
// and outputs and no internal node can overflow unseen.
//
// Fixed point: inputs and outputs are Q20 signals; the section histories are kept G guard
// bits finer, in Q(20+G) on int32 (G = 4 for velocities: range +-128 rad/s, resolution
// 6e-8 rad/s), because the rounding error of a low-cutoff section is amplified by its
// poles near z = 1. Each section sums its five products exactly in int64 (Q29 coefficients
// times Q(20+G) values), exact even where a partial sum leaves int64, then rounds once. A
// design whose coefficients are small enough that no sum can leave int64 (every Butterworth
// low-pass: sums_fit_int64) is summed without the checks; the Config records the test of
// each design, so no cycle tests the sums once per section.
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

  // acc + v (or acc - v) modulo 2^64, counting in `wraps` how often the exact sum passed
  // int64's ends (+1 up, -1 down). The exact sum is then acc + wraps * 2^64: a sum that leaves
  // int64 and comes back is still exact. The test is a branch taken only on a wrap, so an
  // addition costs what it costs unchecked (ADDS, ADCS, BVS on a Cortex-M).
  static constexpr void accumulate(std::int64_t& acc, std::int64_t v, bool subtract, int& wraps) {
    const bool wrapped = subtract ? __builtin_sub_overflow(acc, v, &acc) : __builtin_add_overflow(acc, v, &acc);
    if (wrapped) [[unlikely]] wraps += ((v > 0) != subtract) ? 1 : -1;
  }

  // sos_filter_design.hpp: whether no partial sum of a section can leave int64.
  static constexpr bool sums_fit_int64(const SosDesign& d) { return sos_sums_fit_int64(d); }

  // Sets every history to the steady state of a constant input x (DC gain 1 per section).
  constexpr void reset(FixedArith::Signal x, fx::Status& st) {
    const std::int32_t v = fx::rescale_dyn(x.raw, FixedArith::kSignalFrac, kFrac, st);
    for (auto& s : h) s = {v, v, v, v};
  }

  // sums_fit: sums_fit_int64(d), which the detector's Config carries (computed once, when
  // it is made); false checks every addition.
  constexpr FixedArith::Signal step(const SosDesign& d, FixedArith::Signal in, fx::Status& st, bool sums_fit = false) {
    std::int32_t x = fx::rescale_dyn(in.raw, FixedArith::kSignalFrac, kFrac, st);
    const int n = d.sections < kMaxSosSections ? d.sections : kMaxSosSections;
    // One loop per case, so that the test is made once per filter step, not per section.
    if (sums_fit) {
      for (int i = 0; i < n; ++i) x = section_unchecked(d.section_q29[i], h[i], x, st);
    } else {
      for (int i = 0; i < n; ++i) x = section_checked(d.section_q29[i], h[i], x, st);
    }
    return {fx::rescale_dyn(x, kFrac, FixedArith::kSignalFrac, st)};
  }

 private:
  static constexpr std::int32_t push(History& s, std::int32_t x, std::int32_t y) {
    s.x2 = s.x1;
    s.x1 = x;
    s.y2 = s.y1;
    s.y1 = y;
    return y;
  }

  // No partial sum can leave int64 (sums_fit_int64), and no coefficient is INT32_MIN, so -a1
  // and -a2 exist in int32: five multiply-accumulates (SMLAL on a Cortex-M), no checks.
  static constexpr std::int32_t section_unchecked(const SosSectionQ29& c, History& s, std::int32_t x, fx::Status& st) {
    std::int64_t acc = static_cast<std::int64_t>(c.b0) * x;
    acc += static_cast<std::int64_t>(c.b1) * s.x1;
    acc += static_cast<std::int64_t>(c.b2) * s.x2;
    acc += static_cast<std::int64_t>(-c.a1) * s.y1;
    acc += static_cast<std::int64_t>(-c.a2) * s.y2;
    return push(s, x, fx::saturate(fx::round_shift(acc, kSosCoefFrac), st));
  }

  // Each product is below 2^62 in magnitude (|c| <= 2^31, |v| <= 2^31), the sum of five may
  // not be: accumulate() keeps it exact. a1 and a2 products are subtracted, not negated
  // first (-INT32_MIN does not exist in int32).
  static constexpr std::int32_t section_checked(const SosSectionQ29& c, History& s, std::int32_t x, fx::Status& st) {
    int wraps = 0;
    std::int64_t acc = static_cast<std::int64_t>(c.b0) * x;
    accumulate(acc, static_cast<std::int64_t>(c.b1) * s.x1, false, wraps);
    accumulate(acc, static_cast<std::int64_t>(c.b2) * s.x2, false, wraps);
    accumulate(acc, static_cast<std::int64_t>(c.a1) * s.y1, true, wraps);
    accumulate(acc, static_cast<std::int64_t>(c.a2) * s.y2, true, wraps);
    if (wraps != 0) [[unlikely]] {  // the exact sum is beyond int64, so beyond any output
      st.saturated = true;
      return push(s, x, wraps > 0 ? fx::kMax : fx::kMin);
    }
    return push(s, x, fx::saturate(fx::round_shift(acc, kSosCoefFrac), st));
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

  static constexpr bool sums_fit_int64(const SosDesign&) { return true; }

  constexpr double step(const SosDesign& d, double in, fx::Status&, bool = false) {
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
