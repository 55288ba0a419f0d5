// The detector's own state estimate (firmware/detector/detector.hpp, estimate_state: the
// backward difference of the angles through the velocity filter, the difference of the
// filtered velocity through the acceleration filter, both filters at rest on the first
// sample), run in double precision on a sampled position signal. It is not a copy: it steps
// a real Detector<DoubleArith, ...> and reads Output::qd and Output::qdd, so B_Q describes
// the estimator the firmware runs, including its first-sample rule.
#pragma once

#include <memory>

#include "tauguard/firmware/detector/sos_filter_design.hpp"

namespace tauguard::calibration::band {

class StateEstimator {
 public:
  virtual ~StateEstimator() = default;
  // One control cycle: the measured angles q[0..n) in; the estimates qd, qdd out.
  virtual void step(const double* q, double* qd, double* qdd) = 0;
  virtual int dof() const = 0;
};

// The largest joint count the detector is instantiated for here (host_sim's kMaxDof).
inline constexpr int kMaxEstimatorDof = 7;

// A fresh estimator (at rest, not yet primed) for n joints (1..kMaxEstimatorDof), the same
// filter on velocity and acceleration as the shipped defaults use, at sample_time seconds.
// Throws std::invalid_argument for an n out of range or a sample_time <= 0.
std::unique_ptr<StateEstimator> make_detector_estimator(int n, const detector::SosDesign& filter, double sample_time);

}  // namespace tauguard::calibration::band
