// Reading and validating a tauguard-log-1 file. Every rejection is a LogError whose message
// names the file, the line, and where it applies the column and the value, so that a bad
// log can be fixed without guessing.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/formats/log/log_format.hpp"

namespace tauguard::calibration {

class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LogReadOptions {
  std::string robot;              // non-empty: the log must be for this robot
  double period_tolerance = 0.1;  // a time step may differ from the period by this fraction of it
  int min_rows = 100;             // fewer data rows than this cannot calibrate anything
};

struct Log {
  std::string file;
  LogHeader header;
  std::vector<double> t;
  std::vector<double> q, tau_m, tau_s;  // row-major: [k * dof + j]; tau_s empty without sensors

  int rows() const { return static_cast<int>(t.size()); }
  int dof() const { return header.dof; }
  double q_at(int k, int j) const { return q[static_cast<std::size_t>(k * header.dof + j)]; }
};

Log read_log(const std::string& path, const LogReadOptions& options = {});

}  // namespace tauguard::calibration
