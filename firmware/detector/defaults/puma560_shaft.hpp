// Documented default parameters of the detector for the PUMA 560 holding the shaft (robot
// 'puma560_shaft', robots/puma560_shaft.yaml): the thesis's section 5.4.2 uses "the same
// values of gamma, eps_fr and alpha as given in Table 5.3", so these are the PUMA's own
// defaults (defaults/puma560.hpp). They read friction and limits from the PUMA's
// generated constants; the shaft changes only link 6's inertia, and the checks below fail
// the build if the two generated models ever disagree on anything else they use.
//
//   kPuma560ShaftDefaults   Parameters<6>;   kPuma560ShaftFixedConfig   its quantisation
#pragma once

#include "detector/defaults/puma560.hpp"
#include "detector/defaults/same_constants.hpp"
#include "puma560_shaft/puma560_shaft_model.hpp"

namespace tauguard::detector::defaults {

namespace puma560_shaft_check {
namespace a = ::tauguard::generated::puma560;
namespace b = ::tauguard::generated::puma560_shaft;
static_assert(same_constants(a::kCoulombPositive, b::kCoulombPositive));
static_assert(same_constants(a::kCoulombNegative, b::kCoulombNegative));
static_assert(same_constants(a::kViscous, b::kViscous));
static_assert(same_constants(a::kHasLuGre, b::kHasLuGre));
static_assert(same_constants(a::kLuGreSigma0, b::kLuGreSigma0));
static_assert(same_constants(a::kLuGreSigma1, b::kLuGreSigma1));
static_assert(same_constants(a::kLuGreSigma2, b::kLuGreSigma2));
static_assert(same_constants(a::kLuGreCoulomb, b::kLuGreCoulomb));
static_assert(same_constants(a::kLuGreStiction, b::kLuGreStiction));
static_assert(same_constants(a::kLuGreStribeckVelocity, b::kLuGreStribeckVelocity));
static_assert(same_constants(a::kPositionMin, b::kPositionMin));
static_assert(same_constants(a::kPositionMax, b::kPositionMax));
static_assert(same_constants(a::kTorqueLimit, b::kTorqueLimit));
static_assert(same_constants(a::kVelocityLimit, b::kVelocityLimit));
static_assert(same_constants(a::kAccelerationLimit, b::kAccelerationLimit));
}  // namespace puma560_shaft_check

inline constexpr Parameters<6> kPuma560ShaftDefaults = kPuma560Defaults;
inline constexpr Config<FixedArith, 6> kPuma560ShaftFixedConfig = quantize<FixedArith>(kPuma560ShaftDefaults);

}  // namespace tauguard::detector::defaults
