// The Table 3.1 procedure on one trajectory (thesis section 3.6.1: "adding a white noise to
// the trajectory signal ... filtered using the fifth-order Butterworth filter ...
// substituted in (3.18)"): sample the reference q(t) every period, add the position noise,
// run the detector's estimator (detector_estimator.hpp) and compare its qd^, qdd^ with the
// reference's own qd, qdd.
//
// Window: from `skip` (the estimator's start-up transient when the trajectory starts in
// motion, 0 when it starts at rest, where the filters' rest state is the true one) to the
// trajectory's end plus one transient length: the arm rests at its end point, but the
// estimate is still catching up with the last deceleration, and the detector keeps
// watching.
#pragma once

#include <functional>
#include <optional>

#include "tauguard/calibration/band/position_noise.hpp"
#include "tauguard/calibration/band/q_errors.hpp"
#include "tauguard/firmware/detector/sos_filter_design.hpp"
#include "tauguard/formats/trajectory/trajectory.hpp"

namespace tauguard::calibration::band {

struct RunSettings {
  const detector::SosDesign* filter = nullptr;
  double sample_time = 1e-3;       // s
  NoiseModel noise;                // seed of this trajectory's noise
  std::optional<double> skip_s;    // s; unset: automatic (see above)
  int trajectory_index = 0;        // recorded with each maximum
  // Called for every compared sample with the true and the estimated velocities (n each),
  // e.g. for the friction term (friction_bound.hpp).
  std::function<void(const double* qd_true, const double* qd_hat)> on_sample;
};

struct RunResult {
  QErrorBounds bounds;
  double skipped_s = 0;   // start of the compared window
  double end_s = 0;       // end of the compared window (duration + tail)
  bool starts_at_rest = false;
  long samples = 0;       // samples compared
};

// Throws std::invalid_argument for a robot/trajectory joint count the estimator lacks or a
// negative skip.
RunResult measure_q_errors(const sim::Trajectory& trajectory, const RunSettings& settings);

}  // namespace tauguard::calibration::band
