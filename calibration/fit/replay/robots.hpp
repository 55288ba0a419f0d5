// The robots the replay can run the detector for: those of the build's registry
// (tauguard_robots.hpp, generated from the robots' detector files), the one list that knows them.
#pragma once

#include <stdexcept>
#include <string>
#include <type_traits>

#include "tauguard/firmware/detector/arith.hpp"
#include "tauguard_robots.hpp"

namespace tauguard::calibration {

// The robots' names, comma separated, for messages.
inline std::string replay_robots() { return ::tauguard::detector::kRobotNames; }

// Calls visit(std::type_identity<Model<DoubleArith>>{}, defaults) for the robot named.
template <class Visit>
decltype(auto) visit_robot(const std::string& robot, Visit&& visit) {
#define TAUGUARD_VISIT(name)                                                                              \
  if (robot == #name) {                                                                                   \
    return visit(std::type_identity<::tauguard::detector::models::name::Model<::tauguard::detector::DoubleArith>>{}, \
                 ::tauguard::detector::robots::name::kDefaults);                                          \
  }
  TAUGUARD_ROBOTS(TAUGUARD_VISIT)
#undef TAUGUARD_VISIT
  throw std::invalid_argument("no detector model is built for robot '" + robot + "' (supported: " + replay_robots() + ")");
}

}  // namespace tauguard::calibration
