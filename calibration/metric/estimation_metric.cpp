#include "tauguard/calibration/metric/estimation_metric.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tauguard::calibration {

MetricResult estimation_metric(MetricIntegrand& integrand, const sim::Trajectory& trajectory,
                               const MetricOptions& opt) {
  const int n = integrand.dof();
  if (trajectory.dof() != n) {
    throw std::invalid_argument("estimation metric: the trajectory has " + std::to_string(trajectory.dof()) +
                                " joints, the robot " + std::to_string(n));
  }
  if (!std::isfinite(opt.step) || opt.step <= 0) {
    throw std::invalid_argument("estimation metric: the step must be > 0, got " + std::to_string(opt.step));
  }
  MetricResult r;
  r.joint_weights = opt.joint_weights.size() == 0 ? Eigen::VectorXd::Ones(n) : opt.joint_weights;
  if (r.joint_weights.size() != n) {
    throw std::invalid_argument("estimation metric: " + std::to_string(r.joint_weights.size()) +
                                " joint weights for a robot of " + std::to_string(n) + " joints");
  }
  for (int j = 0; j < n; ++j) {
    if (!std::isfinite(r.joint_weights(j)) || r.joint_weights(j) < 0) {
      throw std::invalid_argument("estimation metric: joint weight " + std::to_string(j + 1) + " must be >= 0");
    }
  }
  r.t_start = 0.0;
  r.t_end = trajectory.duration();
  r.q_term_joint = Eigen::VectorXd::Zero(n);
  r.theta_term_joint = Eigen::VectorXd::Zero(n);

  auto sample = [&](double t) {
    const sim::Reference ref = trajectory.at(t);
    return integrand(Eigen::VectorXd(ref.q), Eigen::VectorXd(ref.qd), Eigen::VectorXd(ref.qdd));
  };
  for (const TimeWeight::Piece& piece : opt.time_weight.pieces(r.t_start, r.t_end)) {
    if (piece.weight == 0.0) continue;  // contributes nothing; spares the evaluations
    const double span = piece.t1 - piece.t0;
    // The relative slack keeps a span that is a whole number of steps from getting one more.
    const auto steps = static_cast<std::size_t>(std::max(1.0, std::ceil(span / opt.step * (1.0 - 1e-12))));
    const double h = span / static_cast<double>(steps);
    for (std::size_t i = 0; i <= steps; ++i) {
      // Times from the piece's ends, not by accumulating h, so the last sample is t1 exactly.
      const double t = piece.t0 + span * static_cast<double>(i) / static_cast<double>(steps);
      const double c = (i == 0 || i == steps ? 0.5 : 1.0) * h * piece.weight;
      const JointTerms f = sample(t);
      r.q_term_joint += c * f.q_term.cwiseProduct(r.joint_weights);
      r.theta_term_joint += c * f.theta_term.cwiseProduct(r.joint_weights);
    }
    r.steps += steps;
  }
  r.q_term = r.q_term_joint.sum();
  r.theta_term = r.theta_term_joint.sum();
  r.em = r.q_term + r.theta_term;
  return r;
}

}  // namespace tauguard::calibration
