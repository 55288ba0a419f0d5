// tauguard-band's command line, parsed and checked before anything is loaded.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/apps/common/command_line.hpp"

namespace tauguard::calibration::band {

// Bad command line or input: exit status 2; the message names the option or file and the value.
using UsageError = apps::UsageError;

struct BandOptions {
  bool help = false;
  std::string robot_path, urdf_overrides;
  std::vector<std::string> trajectories;
  std::string filter = "butterworth5_20hz_1khz";
  double encoder_counts = 0;  // counts/rev, 0: no quantisation
  double noise_sigma = 0;     // rad
  std::uint64_t seed = 1;
  std::optional<double> skip_s;
  double theta_relative = 0.02;   // eq. 3.40
  std::string theta_bounds_path;  // absolute B_theta instead
  double friction_uncertainty = 0.1;
  double friction_deadband = 0.01;
  std::vector<double> tau_l_error;  // N m, one or per joint; empty: 0
  std::vector<double> b_d;          // N m, one or per joint; empty: 0
  std::string out_path;             // band file; empty: print only
};

extern const char* const kBandUsage;

BandOptions parse_band_options(const std::vector<std::string>& args);

}  // namespace tauguard::calibration::band
