// tauguard-em's command line, parsed and checked before anything is loaded. Everything that
// needs the robot (the number of weights, joint numbers in range) is checked by
// em_command.cpp once the robot is read.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/apps/common/command_line.hpp"

#include "tauguard/calibration/metric/time_weight.hpp"

namespace tauguard::calibration {

// A bad command line or bad input: exit status 2, the message names the option or file and
// the value. (The command line itself goes through apps/common/command_line.hpp.)
using UsageError = apps::UsageError;

struct EmOptions {
  bool help = false;
  std::string robot_path, urdf_overrides, trajectory_path, band_path;  // band "": the robot's default
  std::vector<double> joint_weights;  // empty: all 1
  std::vector<std::string> time_weight_texts;  // as given, for the report
  TimeWeight time_weight;
  double step = 1e-3;
  std::optional<std::vector<int>> joints;  // 1-based; only these contribute
  std::vector<int> held_joints;            // 1-based; their rates' B_Q set to 0
  bool per_joint = false;
};

extern const char* const kEmUsage;

// Throws UsageError.
EmOptions parse_em_options(const std::vector<std::string>& args);

// "a,b,c" as numbers (finite, >= 0) or as 1-based joint numbers (>= 1, no repeats);
// "t0:t1:w" as a time-weight interval. `option` names the option in messages.
std::vector<double> parse_weights(const std::string& option, const std::string& text);
std::vector<int> parse_joint_list(const std::string& option, const std::string& text);
TimeWeightInterval parse_time_weight(const std::string& option, const std::string& text);

}  // namespace tauguard::calibration
