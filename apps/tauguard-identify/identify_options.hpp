// The command line of tauguard-identify, parsed into its options. A bad option or value is
// an apps::UsageError naming the option and the value.
#pragma once

#include <string>
#include <vector>

#include "tauguard/identification/data/log_samples.hpp"
#include "tauguard/identification/estimation/elimination.hpp"
#include "tauguard/identification/regression/accumulate_samples.hpp"
#include "tauguard/identification/regression/column_layout.hpp"

namespace tauguard::identification {

struct IdentifyOptions {
  std::vector<std::string> logs;
  std::string robot;   // required
  std::string out;     // parameter file; empty: report only
  std::string torque_name = "sensor";
  SamplePreparation preparation;
  FrictionColumns friction;
  RowSelection rows;
  EliminationOptions elimination;
  bool eliminate = true;
  bool keep_friction = false;  // friction columns are never eliminated
  bool elasticity = false;     // eq. 2.12's D_j / K_j columns (torque-sensor data only)
  double segment_s = 60.0;      // meta-analysis segment length (the thesis: one minute)
  double confidence_sigmas = 3.0;
  bool help = false;
  bool quiet = false;
};

extern const char* const kIdentifyUsage;

// Throws apps::UsageError (apps/common/command_line.hpp).
IdentifyOptions parse_identify_options(int argc, char** argv);

}  // namespace tauguard::identification
