// GENERATED FILE - DO NOT EDIT.
// Generator: tauguard-filter 1 (codegen/filters)
// Regenerate (from the source root): tauguard-filter --order 5 --cutoff-hz 20 --rate-hz 333.3333333333333 --name butterworth5_20hz_333hz --out firmware/generated/filters
//   (all shipped filters: cmake --build --preset release --target regenerate_filters)
//
// Design: digital Butterworth low-pass, order 5, cutoff 20 Hz, sample rate 333.3333333333333 Hz (period 3.000000 ms),
//   bilinear transform with the cutoff prewarped: Omega = 2 fs tan(pi fc/fs) = 127.17346814571117 rad/s;
//   3 section(s) (2 second-order, 1 first-order), each with unit DC gain, ordered by increasing pole radius.
// -3 dB check: |H(f_c)| = 0.70710678118654702 (1/sqrt(2) = 0.70710678118654746), -3.010300 dB
// DC gain: double cascade 1.0, Q29 cascade 1.0 (error 0.0)
// Group delay at DC: 8.4820312095077597 samples = 25.446094 ms (Q29 cascade: 8.4820312492026684 samples)
//
// Section s: y[k] = b0 x[k] + b1 x[k-1] + b2 x[k-2] - a1 y[k-1] - a2 y[k-2]; section_q29 holds
// round(c * 2^29) of a1, a2, b0, b2, and b1 = 2^29 + a1 + a2 - b0 - b2 (raw), which keeps the
// quantised DC gain exactly 1 (docs/filters.md).
#pragma once

#include "detector/sos_filter_design.hpp"

namespace tauguard::generated::filters {

inline constexpr tauguard::detector::SosDesign kButterworth5_20Hz333Hz = {
    .sections = 3,
    .section =
        {
            {.b0 = 0.16020035088773676, .b1 = 0.16020035088773676, .b2 = 0.0, .a1 = -0.67959929822452647, .a2 = 0.0},
            {.b0 = 0.027054432503514941, .b1 = 0.054108865007029883, .b2 = 0.027054432503514941, .a1 = -1.4328291882852706, .a2 = 0.54104691829933038},
            {.b0 = 0.031525516933595038, .b1 = 0.063051033867190076, .b2 = 0.031525516933595038, .a1 = -1.6696221897231773, .a2 = 0.79572425745755748},
        },
    .section_q29 =
        {
            {.b0 = 86006908, .b1 = 86006909, .b2 = 0, .a1 = -364857095, .a2 = 0},
            {.b0 = 14524738, .b1 = 29049475, .b2 = 14524738, .a1 = -769244313, .a2 = 290472352},
            {.b0 = 16925133, .b1 = 33850266, .b2 = 16925133, .a1 = -896371588, .a2 = 427201208},
        },
};

}  // namespace tauguard::generated::filters
