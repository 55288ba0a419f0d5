// The run-time cascade of second-order sections (design: sos_filter_design.hpp), one filter
// state per joint signal. Direct form I, so that the state is the filter's own past inputs
// and outputs and no internal node can overflow unseen; a section's past outputs are the
// next section's past inputs, so the cascade keeps two values per signal.
//
// Fixed point: inputs and outputs are Q20 signals; the section histories are kept G guard
// bits finer, in Q(20+G) on int32 (G = 4 for velocities: range +-128 rad/s, resolution
// 6e-8 rad/s), because the rounding error of a low-cutoff section is amplified by its
// poles near z = 1. Each section sums its five products exactly in int64 (Q29 coefficients
// times Q(20+G) values), exact even where a partial sum leaves int64, then rounds once. A
// design whose coefficients are small enough that no sum can leave int64 (every Butterworth
// low-pass: sums_fit_int64) is summed without the checks, from the coefficients with a1 and
// a2 negated; the Config carries that form of each design (sos_unchecked_sums), so no
// cycle tests the sums once per section or negates a coefficient.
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
  // The last two values of each signal of the cascade: past[0] the input's, past[i] the
  // output's of section i (which is the input of section i + 1: one history serves both).
  struct Past {
    std::int32_t v1 = 0, v2 = 0;  // at k-1 and k-2
  };
  Past past[kMaxSosSections + 1] = {};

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

  // sums: the design's unchecked form (sos_unchecked_sums), which the detector's Config
  // carries (made once, with the Config); when its `fit` is false every addition is checked.
  constexpr FixedArith::Signal step(const SosDesign& d, const SosUncheckedSums& sums, FixedArith::Signal in,
                                    fx::Status& st) {
    std::int32_t x = fx::rescale_dyn(in.raw, FixedArith::kSignalFrac, kFrac, st);
    const int n = d.sections < kMaxSosSections ? d.sections : kMaxSosSections;
    // Section i reads past[i] and past[i + 1] and then moves past[i] on by one sample; the
    // output's history, past[n], moves last. x1 and x2 carry a section's output history
    // into the next section as its input history, loaded once.
    std::int32_t x1 = past[0].v1, x2 = past[0].v2;
    // One loop per case, so that the test is made once per filter step, not per section.
    if (sums.fit) {
#pragma GCC unroll 4
      for (int i = 0; i < n; ++i) {
        const Past out = past[i + 1];
        const std::int32_t y = section_unchecked(sums.section[i], x, x1, x2, out.v1, out.v2, st);
        past[i] = {x, x1};
        x = y;
        x1 = out.v1;
        x2 = out.v2;
      }
    } else {
      for (int i = 0; i < n; ++i) {
        const Past out = past[i + 1];
        const std::int32_t y = section_checked(d.section_q29[i], x, x1, x2, out.v1, out.v2, st);
        past[i] = {x, x1};
        x = y;
        x1 = out.v1;
        x2 = out.v2;
      }
    }
    past[n] = {x, x1};
    return {fx::rescale_dyn(x, kFrac, FixedArith::kSignalFrac, st)};
  }

  // The design alone: every addition checked.
  constexpr FixedArith::Signal step(const SosDesign& d, FixedArith::Signal in, fx::Status& st) {
    return step(d, SosUncheckedSums{}, in, st);
  }

 private:
  // No partial sum can leave int64 (sums_fit_int64): five multiply-accumulates (SMLAL on a
  // Cortex-M) of c = {b0, b1, b2, -a1, -a2}, no checks. The sum starts at the rounding half,
  // so that the rounded output is its floor: round_shift's value (ties up), and |sum| <=
  // (2^32 - 1) 2^31 leaves room for the half in int64.
  static constexpr std::int32_t section_unchecked(const std::int32_t (&c)[5], std::int32_t x, std::int32_t x1,
                                                  std::int32_t x2, std::int32_t y1, std::int32_t y2, fx::Status& st) {
    std::int64_t acc = std::int64_t{1} << (kSosCoefFrac - 1);
    acc += static_cast<std::int64_t>(c[0]) * x;
    acc += static_cast<std::int64_t>(c[1]) * x1;
    acc += static_cast<std::int64_t>(c[2]) * x2;
    acc += static_cast<std::int64_t>(c[3]) * y1;
    acc += static_cast<std::int64_t>(c[4]) * y2;
    return fx::saturate(acc >> kSosCoefFrac, st);
  }

  // Each product is below 2^62 in magnitude (|c| <= 2^31, |v| <= 2^31), the sum of five may
  // not be: accumulate() keeps it exact. a1 and a2 products are subtracted, not negated
  // first (-INT32_MIN does not exist in int32).
  static constexpr std::int32_t section_checked(const SosSectionQ29& c, std::int32_t x, std::int32_t x1,
                                                std::int32_t x2, std::int32_t y1, std::int32_t y2, fx::Status& st) {
    int wraps = 0;
    std::int64_t acc = static_cast<std::int64_t>(c.b0) * x;
    accumulate(acc, static_cast<std::int64_t>(c.b1) * x1, false, wraps);
    accumulate(acc, static_cast<std::int64_t>(c.b2) * x2, false, wraps);
    accumulate(acc, static_cast<std::int64_t>(c.a1) * y1, true, wraps);
    accumulate(acc, static_cast<std::int64_t>(c.a2) * y2, true, wraps);
    if (wraps != 0) [[unlikely]] {  // the exact sum is beyond int64, so beyond any output
      st.saturated = true;
      return wraps > 0 ? fx::kMax : fx::kMin;
    }
    return fx::saturate(fx::round_shift(acc, kSosCoefFrac), st);
  }
};

template <int GuardBits>
struct SosFilter<DoubleArith, GuardBits> {
  // As in the fixed-point filter: past[0] the input's last two values, past[i] section i's.
  struct Past {
    double v1 = 0, v2 = 0;
  };
  Past past[kMaxSosSections + 1] = {};

  static constexpr bool sums_fit_int64(const SosDesign&) { return true; }

  constexpr double step(const SosDesign& d, const SosUncheckedSums&, double in, fx::Status& st) { return step(d, in, st); }

  constexpr double step(const SosDesign& d, double in, fx::Status&) {
    const int n = d.sections < kMaxSosSections ? d.sections : kMaxSosSections;
    double x = in;
    for (int i = 0; i < n; ++i) {
      const SosSection& c = d.section[i];
      const Past p = past[i], out = past[i + 1];
      const double y = c.b0 * x + c.b1 * p.v1 + c.b2 * p.v2 - c.a1 * out.v1 - c.a2 * out.v2;
      past[i] = {x, p.v1};
      x = y;
    }
    past[n] = {x, past[n].v1};
    return x;
  }
};

}  // namespace tauguard::detector
