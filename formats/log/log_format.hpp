// The collision-free log format, tauguard-log-1 (docs/calibration.md): a CSV file of what
// the detector's Input received each cycle, preceded by comment lines naming the format, the
// robot and the control period. host_sim writes it (tauguard-sim --log), the FRI shim is
// to write it, tauguard-calibrate reads it. This header is the one place that names the
// columns, so that the writer and the reader cannot drift apart.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace tauguard::calibration {

inline constexpr const char* kLogFormat = "tauguard-log-1";

struct LogHeader {
  std::string robot;              // the robot's name (lwr4, puma560): the detector model to replay with
  double control_period_s = 0;    // the sample time the rows are spaced by
  int dof = 0;                    // joints: the q columns present
  bool has_tau_s = false;         // joint torque sensor columns present
  // Further '# key: value' lines, in file order (e.g. source, seed, velocity_filter,
  // observer_gain): kept, and some honoured by the replay (docs/calibration.md).
  std::vector<std::pair<std::string, std::string>> metadata;

  // The value of a metadata key, or empty.
  std::string meta(const std::string& key) const {
    for (const auto& [k, v] : metadata) {
      if (k == key) return v;
    }
    return {};
  }
};

// The column names in order: t, q1..qN, tau_m1..tau_mN, then tau_s1..tau_sN if present.
std::vector<std::string> log_columns(int dof, bool has_tau_s);

}  // namespace tauguard::calibration
