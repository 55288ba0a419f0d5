// GENERATED FILE - DO NOT EDIT.
// Generator: tauguard-filter 1 (codegen/filters)
// Regenerate (from the source root): tauguard-filter --order 5 --cutoff-hz 20 --rate-hz 1000 --name butterworth5_20hz_1khz --out firmware/generated/filters
//   (all shipped filters: cmake --build --preset release --target regenerate_filters)
//
// Design: digital Butterworth low-pass, order 5, cutoff 20 Hz, sample rate 1000 Hz (period 1.000000 ms),
//   bilinear transform with the cutoff prewarped: Omega = 2 fs tan(pi fc/fs) = 125.82933450729952 rad/s;
//   3 section(s) (2 second-order, 1 first-order), each with unit DC gain, ordered by increasing pole radius.
// -3 dB check: |H(f_c)| = 0.70710678118655179 (1/sqrt(2) = 0.70710678118654746), -3.010300 dB
// DC gain: double cascade 1.0, Q29 cascade 1.0 (error 0.0)
// Group delay at DC: 25.717913793083408 samples = 25.717914 ms (Q29 cascade: 25.717914805287318 samples)
//
// Section s: y[k] = b0 x[k] + b1 x[k-1] + b2 x[k-2] - a1 y[k-1] - a2 y[k-2]; section_q29 holds
// round(c * 2^29) of a1, a2, b0, b2, and b1 = 2^29 + a1 + a2 - b0 - b2 (raw), which keeps the
// quantised DC gain exactly 1 (docs/filters.md).
#pragma once

#include "detector/sos_filter_design.hpp"

namespace tauguard::generated::filters {

inline constexpr tauguard::detector::SosDesign kButterworth5_20Hz1Khz = {
    .sections = 3,
    .section =
        {
            {.b0 = 0.059190703818405466, .b1 = 0.059190703818405466, .b2 = 0.0, .a1 = -0.88161859236318907, .a2 = 0.0},
            {.b0 = 0.0035796814043440317, .b1 = 0.0071593628086880634, .b2 = 0.0035796814043440317, .a1 = -1.801557398855377, .a2 = 0.81587612447275315},
            {.b0 = 0.0037956436865151377, .b1 = 0.0075912873730302755, .b2 = 0.0037956436865151377, .a1 = -1.9102454085891221, .a2 = 0.92542798333518261},
        },
    .section_q29 =
        {
            {.b0 = 31777767, .b1 = 31777767, .b2 = 0, .a1 = -473315378, .a2 = 0},
            {.b0 = 1921827, .b1 = 3843653, .b2 = 1921827, .a1 = -967203764, .a2 = 438020159},
            {.b0 = 2037771, .b1 = 4075540, .b2 = 2037771, .a1 = -1025555195, .a2 = 496835365},
        },
};

}  // namespace tauguard::generated::filters
