// tauguard-trajectory-1 file -> the shim's PlayTable (play_table.hpp): the trajectory
// (host_sim/motion's loader, for the robot description given) sampled at the FRI period,
// every sample checked against the shim's plausible joint ranges (the same limits its
// codec applies to the KRC's own command) and the description's velocity limits. Errors
// name the file, the time, the joint and the value.
#pragma once

#include <string>

#include "tauguard/hal/fri/plausibility.hpp"
#include "tauguard/hal/fri_shim/play_table.hpp"

namespace tauguard::fri {

PlayTable load_play_table(const std::string& trajectory_file, const std::string& robot_file, double period_s,
                          const PlausibleRanges& ranges);

}  // namespace tauguard::fri
