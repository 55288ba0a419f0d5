// From a tauguard-log-1 file (docs/calibration.md) to identification samples: the torque
// source chosen (joint torque sensors tau_s, or the commanded tau_m), raw torques checked
// for clipping at the robot's limits, then q and the torques zero-phase filtered with the
// same low-pass (so that they stay aligned), qd and qdd by central differences of the
// filtered q (and d/dt tau of the filtered torque), the ends dropped (where the filter had no data on one side) and the rest
// down-sampled. Every rejection names the file, the line, the column and the value.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/identification/data/zero_phase_filter.hpp"
#include "tauguard/formats/log/log_reader.hpp"
#include "tauguard/identification/model/robot_model.hpp"

namespace tauguard::identification {

enum class TorqueSource { sensor, commanded };

struct SamplePreparation {
  TorqueSource torque = TorqueSource::sensor;
  int filter_order = 4;
  double cutoff_hz = 10.0;     // of the zero-phase low-pass on q and the torques
  int downsample = 10;         // keep every k-th sample after differentiation
  double edge_s = -1;          // s dropped at both ends; < 0: 3 / cutoff_hz
  double clip_fraction = 0.98; // |tau| at or above this fraction of the torque limit: clipped
};

struct Samples {
  std::string source;  // file name, for messages
  int dof = 0;
  std::vector<double> t;                // s
  std::vector<double> q, qd, qdd, tau;  // row-major [k * dof + j]
  std::vector<double> tau_dot;          // d/dt of the filtered tau, same layout (eq. 2.12)
  int count() const { return static_cast<int>(t.size()); }
};

class DataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Samples prepare_samples(const calibration::Log& log, const RobotModel& robot, const SamplePreparation& options);

// The 1-based line of the file on which data row 0 stands (after the comment and column
// lines), for messages; 0 when the file cannot be read again.
int first_data_line(const std::string& path);

}  // namespace tauguard::identification
