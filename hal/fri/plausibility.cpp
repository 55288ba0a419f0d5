#include "tauguard/hal/fri/plausibility.hpp"

#include "lwr4/lwr4_detector.hpp"

namespace tauguard::fri {

PlausibleRanges lwr4_plausible_ranges() {
  namespace gen = ::tauguard::generated::lwr4;
  // The detector's own monitor limits (robots/lwr4_detector.yaml, monitors:), so that the
  // shim and the detector judge a sample alike.
  constexpr const auto& d = ::tauguard::detector::robots::lwr4::kDefaults;
  static_assert(gen::kDof == kJoints, "the FRI carries seven joints, as the LWR has");
  PlausibleRanges r;
  for (int j = 0; j < kJoints; ++j) {
    r.position_min[j] = static_cast<float>(d.position_min[j]);
    r.position_max[j] = static_cast<float>(d.position_max[j]);
    r.torque_max[j] = static_cast<float>(d.motor_torque_max[j]);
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
