// tauguard-em: loads the robot, its model band and a trajectory, computes EM[q] and prints
// it. A function over streams so that the tests run the program's whole path in-process and
// check its exit status and messages.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace tauguard::calibration {

// Exit status: 0 success, 2 bad input (options, files; the message names the option or file
// and the value), 1 a run-time failure.
int run_em_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace tauguard::calibration
