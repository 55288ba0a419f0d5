#include "tauguard/hal/fri/plausibility.hpp"

#include "tauguard/firmware/detector/defaults/monitor_limits.hpp"
#include "tauguard/firmware/generated/lwr4/lwr4_model.hpp"

namespace tauguard::fri {

PlausibleRanges lwr4_plausible_ranges() {
  namespace gen = ::tauguard::generated::lwr4;
  namespace d = ::tauguard::detector::defaults;
  static_assert(gen::kDof == kJoints, "the FRI carries seven joints, as the LWR has");
  PlausibleRanges r;
  for (int j = 0; j < kJoints; ++j) {
    r.position_min[j] = static_cast<float>(gen::kPositionMin[j] - d::kPositionMargin);
    r.position_max[j] = static_cast<float>(gen::kPositionMax[j] + d::kPositionMargin);
    r.torque_max[j] = static_cast<float>(d::kTorqueFactor * gen::kTorqueLimit[j]);
    r.external_torque_max[j] = static_cast<float>(2.0 * gen::kTorqueLimit[j]);
  }
  r.mass_max = 50.0f;
  r.reach_m = 1.5f;
  r.rotation_max = 1.001f;
  r.sample_time_min = 0.00095f;
  r.sample_time_max = 0.105f;
  return r;
}

}  // namespace tauguard::fri
