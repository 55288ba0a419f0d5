// The joint counts a robot of a build may have, for the host code that instantiates a
// template per joint count once for every robot (host_sim's detector settings, the replay
// files): one list, not one per place.
#pragma once

namespace tauguard::detector {
inline constexpr int kMaxJoints = 16;
}  // namespace tauguard::detector

#define TAUGUARD_JOINT_COUNTS(X) \
  X(1) X(2) X(3) X(4) X(5) X(6) X(7) X(8) X(9) X(10) X(11) X(12) X(13) X(14) X(15) X(16)
