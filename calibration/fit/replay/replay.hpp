// Replaying a log through the firmware detector (its double-precision twin: the same
// sources, detector/detector.hpp with the robot's generated model) to get per cycle what
// the thresholds see: r (eq. 4.4), r_s (4.9), h (5.30), the friction estimate, the lags
// K_I/(s+K_I) of the friction estimate and of sgn(qd) (eq. 5.33, 5.39), the velocity bin
// and the measured sum of eq. 4.21, and the band edges of the constant, time-variant and
// velocity-based families with the parameters in force; with ReplayOptions::model_based
// also the model-based family's direct estimate tau_c (eq. 3.16) and its band B_c (eq. 3.36).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "tauguard/firmware/detector/families/all.hpp"
#include "tauguard/formats/calibration/calibration.hpp"
#include "tauguard/formats/log/log_reader.hpp"

namespace tauguard::calibration {

// The bands the calibration fits and judges: the detector's families (their descriptions,
// firmware/detector/families/, say what each watches), indexed by Family, and listed in the
// families' order (kBandOrder: the fit tables and the calibration file's checks).
using Band = detector::Family;
inline constexpr int kNumBands = detector::kNumFamilies;
inline constexpr auto kBandOrder = [] {
  std::array<Band, kNumBands> order{};
  int i = 0;
  for (const detector::FamilyInfo& f : detector::kFamilyInfo) order[static_cast<std::size_t>(i++)] = f.id;
  return order;
}();
inline const char* band_name(Band b) { return detector::family_name(b); }
// Watches r_s (constant_sensor, velocity_sensor).
inline bool band_uses_sensor(Band b) { return detector::family_residual(b) == detector::Residual::kSensor; }

// Per cycle and joint, row-major [k * dof + j].
struct Series {
  std::string file;
  int dof = 0, rows = 0;
  bool has_r_s = false;  // the robot has torque sensors and the log their readings
  bool has_model_band = false;  // replayed with ReplayOptions::model_based: tau_c and B_c are set
  std::vector<double> t, q, qd, r, r_s, h, tau_fr, friction_lag, sign_lag;
  std::vector<double> tau_c;  // the model-based family's direct estimate (eq. 3.16), with has_model_band
  // The velocity tables' bin of qd as the detector looks it up (0 .. velocity_bins - 1), and
  // eq. 4.21's measured right-hand side with M_s = M (eq. 4.47):
  // (tau_s - tau_fr,L) - (tau_m - tau_fr), which estimates tau_sfe(qd) + tau_fme(qd).
  std::vector<int> bin;
  std::vector<double> sensor_motor_gap;
  std::vector<double> lower[kNumBands], upper[kNumBands];
  // Per joint: the detector's lag constants (y[k] = phi y[k-1] + w (x[k] + x[k-1]), lag.hpp),
  // so that a fit can lag its own regressors exactly as the detector lags the tables.
  std::vector<double> lag_phi, lag_input;
  int velocity_bins = 0;          // the table layout the bins refer to
  double velocity_bin_width = 0;  // rad/s

  double at(const std::vector<double>& v, int k, int j) const { return v[static_cast<std::size_t>(k * dof + j)]; }
  // What band b watches: r, r_s (band_uses_sensor) or tau_c (model_based).
  const std::vector<double>& residual(Band b) const;
  // Whether this replay has band b at all (r_s needs torque sensors, model_based the option).
  bool has_band(Band b) const;
  void resize(int n_rows, int n_dof);
};

// What the robot's defaults say, in the N-independent form the fits use.
struct RobotDefaults {
  std::string robot;
  int dof = 0;
  bool has_torque_sensors = false;
  std::vector<double> observer_gain;
  std::vector<JointCalibration> joints;  // every field set, from the defaults
};
RobotDefaults robot_defaults(const std::string& robot);  // throws std::invalid_argument

struct ReplayOptions {
  std::string velocity_filter;        // overrides the log's '# velocity_filter:' (else the defaults')
  std::vector<double> observer_gain;  // overrides the log's '# observer_gain:' (else the defaults')
  // Also replay the model-based family (its generated band is the expensive part of a step,
  // about twice the replay's time) for its band constant's fit.
  bool model_based = false;
};

// The detector's setup of a replay: the robot's defaults at the log's control period,
// with the log's (or the options') filter and K_I, and the calibration if given.
struct ReplaySetup {
  double sample_time = 0;
  std::vector<double> observer_gain;
  std::string velocity_filter;  // empty: the defaults'
};

// Throws std::invalid_argument (unknown robot, filter, bad metadata) or CalibrationError.
Series replay(const Log& log, const Calibration* calibration, const ReplayOptions& options, ReplaySetup* setup = nullptr);

}  // namespace tauguard::calibration
