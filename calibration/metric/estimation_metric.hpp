// The trajectory estimation metric of the thesis (eq. 3.28, 3.32):
//   EM[q] = integral over [t_s, t_f] of w_t(t) sum_j w_j (A_j(t) + B_j(t)) dt
// with A_j, B_j the B_Q and B_Theta terms of metric_integrand.hpp evaluated on the
// reference trajectory (q, qd, qdd from the trajectory itself, not from a simulation), over
// the trajectory's span [0, duration].
//
// Integration: the composite trapezoid rule on every piece of constant w_t, with the largest
// step that divides the piece into equal steps no longer than `step`. Trapezoid rather than
// Simpson because the integrand has kinks wherever a term inside |.| changes sign (and
// w_t jumps), where Simpson's higher order is lost; the trapezoid rule stays second order
// there and needs no even step count (docs/calibration.md has the step-halving check).
#pragma once

#include <Eigen/Dense>
#include <cstddef>

#include "tauguard/calibration/metric/metric_integrand.hpp"
#include "tauguard/calibration/metric/time_weight.hpp"
#include "tauguard/formats/trajectory/trajectory.hpp"

namespace tauguard::calibration {

struct MetricOptions {
  Eigen::VectorXd joint_weights;  // w_j >= 0, one per joint; empty: every joint 1
  TimeWeight time_weight;         // w_t; default 1 throughout
  double step = 1e-3;             // s, the longest integration step
};

struct MetricResult {
  double em = 0;          // N m s
  double q_term = 0;      // the B_Q part of em
  double theta_term = 0;  // the B_Theta part of em
  // Per joint, with w_j and w_t applied: they sum to q_term and theta_term.
  Eigen::VectorXd q_term_joint, theta_term_joint;
  Eigen::VectorXd joint_weights;  // the w_j used
  double t_start = 0, t_end = 0;  // s
  std::size_t steps = 0;          // trapezoid steps over all pieces of nonzero w_t
};

// Throws std::invalid_argument when the options do not fit the robot or trajectory.
MetricResult estimation_metric(MetricIntegrand& integrand, const sim::Trajectory& trajectory,
                               const MetricOptions& options);

}  // namespace tauguard::calibration
