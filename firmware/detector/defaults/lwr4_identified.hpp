// Documented default parameters of the detector for the LWR IV+ with its identified model
// (robot 'lwr4_identified', docs/identification.md): the LWR's own defaults
// (defaults/lwr4.hpp). Its parameter file comes from a torque-sensor fit, whose friction is
// link-side, so the generator kept the description's motor friction; the defaults read the
// friction and the limits from the LWR's generated constants, and the checks below fail the
// build if the two generated models ever disagree on them.
//
//   kLwr4IdentifiedDefaults   Parameters<7>;   kLwr4IdentifiedFixedConfig   its quantisation
#pragma once

#include "detector/defaults/lwr4.hpp"
#include "detector/defaults/same_constants.hpp"
#include "lwr4_identified/lwr4_identified_model.hpp"

namespace tauguard::detector::defaults {

namespace lwr4_identified_check {
namespace a = ::tauguard::generated::lwr4;
namespace b = ::tauguard::generated::lwr4_identified;
static_assert(same_constants(a::kCoulombPositive, b::kCoulombPositive));
static_assert(same_constants(a::kCoulombNegative, b::kCoulombNegative));
static_assert(same_constants(a::kViscous, b::kViscous));
static_assert(same_constants(a::kPositionMin, b::kPositionMin));
static_assert(same_constants(a::kPositionMax, b::kPositionMax));
static_assert(same_constants(a::kTorqueLimit, b::kTorqueLimit));
static_assert(same_constants(a::kVelocityLimit, b::kVelocityLimit));
static_assert(same_constants(a::kAccelerationLimit, b::kAccelerationLimit));
}  // namespace lwr4_identified_check

inline constexpr Parameters<7> kLwr4IdentifiedDefaults = kLwr4Defaults;
inline constexpr Config<FixedArith, 7> kLwr4IdentifiedFixedConfig = quantize<FixedArith>(kLwr4IdentifiedDefaults);

}  // namespace tauguard::detector::defaults
