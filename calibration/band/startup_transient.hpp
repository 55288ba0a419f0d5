// How long the estimator's start-up transient lasts. The detector's filters start at rest
// on the first sample (detector.hpp, estimate_state), so a trajectory that starts in motion
// is seen as a velocity step from 0: the velocity filter's step response and, through the
// differentiator, an impulse of v/T into the acceleration filter. That error is the
// filter's start-up, not its tracking error, and B_Q must not include it.
//
// Measured on the estimator itself: a unit-velocity ramp q = k T from the first sample;
// the transient is over at the first sample after which both |qd^ - 1| and |qdd^| stay
// below `tolerance` times their own peak. At 1e-6 that is about 18 time constants of the
// slowest pole (468 samples, 0.468 s, for butterworth5_20hz_1khz); "5 time constants" would leave
// e^-5 ~ 0.7 % of the initial v/T spike, ~7 rad/s^2 per rad/s of initial velocity at
// 1 kHz, in B_Q.
#pragma once

#include "tauguard/firmware/detector/sos_filter_design.hpp"

namespace tauguard::calibration::band {

inline constexpr double kTransientTolerance = 1e-6;

// In samples. Throws std::runtime_error if the transient has not decayed within 10^6 samples.
int startup_transient_samples(const detector::SosDesign& filter, double sample_time,
                              double tolerance = kTransientTolerance);

}  // namespace tauguard::calibration::band
