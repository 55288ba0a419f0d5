// The velocity-based thresholds of section 4.5.2 fitted to collision-free replays
// (docs/calibration.md, "The velocity-based fit"). Per joint, with Lambda_b the detector's
// lag K_I/(s+K_I) of the indicator "qd is in bin b":
//   (4.45)  r   ~ gamma   h + sum_b tau_fme[b] Lambda_b
//   (4.46)  r_s ~ gamma_s h - sum_b tau_sfe[b] Lambda_b   (the sign of eq. 4.31 and 4.38)
//   (4.21)  (tau_s - tau_fr,L) - (tau_m - tau_fr) ~ tau_fme[bin] + tau_sfe[bin]
// by least squares: (4.45) alone without torque sensors; with them, either the two problems
// apart, or (the thesis's way) as one problem with gamma = gamma_s (eq. 4.47) and the
// equations of eq. 4.21 added. L[b] and U[b] are the extreme errors of the samples in bin
// b, widened about their middle by the margin. Bins with too few samples take the values
// of the nearest bin that has enough, which then also covers their samples.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tauguard/formats/calibration/calibration.hpp"
#include "tauguard/calibration/fit/replay/replay.hpp"

namespace tauguard::calibration {

enum class VelocityProblem { kAuto, kCombined, kSeparate };  // auto: combined where the logs have r_s

struct VelocityFitOptions {
  int min_bin_samples = 100;  // a bin with fewer cycles is not given its own values
  VelocityProblem problem = VelocityProblem::kAuto;
  // The margin of the family on r_s when it differs from the one on r (the margin argument
  // of fit_velocity): each family is widened until it raises no false alarm on validation
  // data, and the two need not need the same (FitOptions::family_margin).
  std::optional<double> sensor_margin;
};

// One family (on r or on r_s) of one joint.
struct VelocityFamilyFit {
  bool fitted = false;
  double gamma = 0;  // fitted, or the defaults' when it cannot be identified
  bool gamma_fitted = false;
  std::vector<double> model_error, lower, upper;  // one per bin of the layout
  double error_rms = 0;                           // rms of the fit's error over every sample
  double half_min = 0, half_max = 0;              // band half-width (U - L)/2 over the filled bins
};

struct VelocityJointFit {
  bool fitted = false;
  bool combined = false;  // one problem through eq. 4.21 (gamma = gamma_s)
  bool has_sensor = false;
  std::vector<long> samples;  // training cycles per bin
  int bins_filled = 0;        // bins with at least min_bin_samples: their own values
  int bins_sparse = 0;        // visited, fewer samples: merged into the nearest filled bin
  double qd_low = 0, qd_high = 0;  // centres of the outermost filled bins, rad/s
  int unknowns = 0, rank = 0;      // of the least-squares problem
  VelocityFamilyFit motor, sensor;
};

// joint 0-based; defaults: the robot's (velocity.gamma, velocity_sensor.gamma); margin as
// for the other families; gamma is held at its default when h spans less than min_h_range.
VelocityJointFit fit_velocity(const std::vector<Series>& training, int joint, const JointCalibration& defaults,
                              const VelocityFitOptions& options, double margin, double min_h_range,
                              std::vector<std::string>& warnings);

}  // namespace tauguard::calibration
