// The tables tauguard-calibrate prints: the fitted values with their band checks on the
// training and evaluation logs, and the fitted values next to the robot's defaults.
#pragma once

#include <string>
#include <vector>

#include "tauguard/calibration/fit/fits/fit.hpp"

namespace tauguard::calibration {

struct LogCheck {
  std::string file;
  std::vector<std::vector<BandCheck>> bands;  // [joint][band]
};

// The calibration file's band checks: per set, fitted joint and fitted band, over the set's
// logs (the same figures as fit_table's).
std::vector<BandCheckRecord> check_records(const FitResult& fit, const std::vector<LogCheck>& training,
                                           const std::vector<LogCheck>& evaluation);

std::string fit_table(const FitResult& fit, const std::vector<LogCheck>& training, const std::vector<LogCheck>& evaluation);

// The robot's default values (robots/<robot>_detector.yaml: Table 5.3 and section 5.4.1
// for puma560, Table 5.7 for lwr4) beside the fitted ones, for the fitted joints.
std::string defaults_table(const FitResult& fit, const RobotDefaults& defaults);

// The velocity-based gamma and gamma_s beside the defaults' (Table 4.2 for lwr4), with the
// range of each fitted model-error table; empty when no joint has a velocity-based fit.
std::string velocity_defaults_table(const FitResult& fit, const RobotDefaults& defaults);

}  // namespace tauguard::calibration
