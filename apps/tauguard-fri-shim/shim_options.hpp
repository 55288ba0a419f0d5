// The command line of tauguard-fri-shim (docs/fri-shim.md lists every option).
#pragma once

#include <string>

#include "tauguard/hal/fri_shim/shim_processor.hpp"

namespace tauguard::fri {

struct ShimOptions {
  std::string address = "0.0.0.0";
  int port = 49938;
  ShimConfig shim;
  std::string calibration_file;
  double stats_every_s = 0;  // > 0: print the counters periodically
  std::string play_file;     // --play: a tauguard-trajectory-1 file to command
  std::string play_robot = "robots/lwr4.yaml";
  double play_period_s = 1e-3;
  double play_start_tolerance_rad = 0.005;
  bool help = false;
};

// Throws std::invalid_argument naming the option and the value ("--port: 'abc' is not ...").
ShimOptions parse_shim_options(int argc, const char* const* argv);

const char* shim_usage();

}  // namespace tauguard::fri
