// Every robot with a generated detector model, for the host programs that choose one by
// name at run time (host_sim's scenes, the calibration replay): the one list that knows
// them. An MCU image includes its own robot's binding and defaults instead.
//
// A robot is one line here, X(name, defaults), with its Model binding in
// detector/models/<name>.hpp and its documented defaults in detector/defaults/<name>.hpp
// (both included below).
#pragma once

#include "detector/defaults/lwr4.hpp"
#include "detector/defaults/lwr4_identified.hpp"
#include "detector/defaults/puma560.hpp"
#include "detector/defaults/puma560_shaft.hpp"
#include "detector/models/lwr4.hpp"
#include "detector/models/lwr4_identified.hpp"
#include "detector/models/puma560.hpp"
#include "detector/models/puma560_shaft.hpp"

#define TAUGUARD_SHIPPED_ROBOTS(X)                                 \
  X(lwr4, ::tauguard::detector::defaults::kLwr4Defaults)          \
  X(lwr4_identified, ::tauguard::detector::defaults::kLwr4IdentifiedDefaults) \
  X(puma560, ::tauguard::detector::defaults::kPuma560Defaults)    \
  X(puma560_shaft, ::tauguard::detector::defaults::kPuma560ShaftDefaults)

namespace tauguard::detector {

namespace shipped_robots_detail {
#define TAUGUARD_NAME(name, defaults) #name ", "
inline constexpr char kJoined[] = TAUGUARD_SHIPPED_ROBOTS(TAUGUARD_NAME);
#undef TAUGUARD_NAME
struct Names {
  char text[sizeof(kJoined) - 2];  // without the last ", "
};
constexpr Names trimmed() {
  Names n{};
  for (unsigned i = 0; i + 3 < sizeof(kJoined); ++i) n.text[i] = kJoined[i];
  return n;
}
inline constexpr Names kNames = trimmed();
}  // namespace shipped_robots_detail

// The names, comma separated, for messages ("lwr4, puma560, ...").
inline constexpr const char* kShippedRobotNames = shipped_robots_detail::kNames.text;

}  // namespace tauguard::detector
