// The integrand of the trajectory estimation metric EM[q] (thesis eq. 3.28, 3.32) at one
// state of a trajectory, per joint j, before the joint and time weights:
//   B_Q term      A_j = sum_k |Y_kj(q) theta_hat| B_Q[k]        (velocity/acceleration errors)
//   B_Theta term  B_j = sum_p |Y_jp(q, qd, qdd)| B_Theta[p]     (base parameter errors)
// with Y_k(q) the regressor pieces of eq. 3.12 (Q_k of eq. 3.11: qdd_i, qd_i qd_j, qd_i^2,
// 1), Y the base regressor and theta_hat the base parameters, all from the robot's derived
// model (codegen/dynamics). The pieces are evaluated by the expression-graph interpreter, so
// every robot description works, not only those whose generated code is compiled in.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/codegen/expr/evaluate.hpp"
#include "tauguard/formats/robot/model_band.hpp"

namespace tauguard::calibration {

struct MetricBounds {
  std::vector<double> b_q;      // one per component of Q, kPieceFactors' order (the constant 1's is 0)
  std::vector<double> b_theta;  // one per base parameter, in its own unit
};

// B_Q and B_Theta of a band file, B_Theta for the model's base parameter values (eq. 3.40).
MetricBounds bounds_from_band(const robot::ModelBand& band, const dynamics::DerivedModel& model);

// Sets B_Q to 0 for every component of Q that involves one of `joints` (0-based): their
// velocity and acceleration taken as known exactly, as for joints a controller holds still
// (the thesis's Table 3.1 lists B_Q for the moving joints 1, 2 and 4 only).
void zero_rate_bounds(MetricBounds& bounds, const std::vector<dynamics::PieceFactor>& factors,
                      const std::vector<int>& joints);

struct JointTerms {
  Eigen::VectorXd q_term;      // A_j, N m
  Eigen::VectorXd theta_term;  // B_j, N m
};

class MetricIntegrand {
 public:
  // `model` must outlive this object: its graph is evaluated in place. Throws
  // std::invalid_argument when the bounds do not fit the model or are not finite and >= 0.
  MetricIntegrand(const dynamics::DerivedModel& model, MetricBounds bounds);

  int dof() const { return n_; }
  const MetricBounds& bounds() const { return bounds_; }
  const dynamics::DerivedModel& model() const { return model_; }

  JointTerms operator()(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);

 private:
  const dynamics::DerivedModel& model_;
  MetricBounds bounds_;
  int n_ = 0, nb_ = 0, l_ = 0;
  expr::Evaluator pieces_;
  // Scratch of one evaluation, kept so that the integration loop does not allocate.
  std::vector<double> inputs_, entries_;
  Eigen::MatrixXd piece_rows_;  // l x n: Y_kj(q) theta_hat
  Eigen::MatrixXd regressor_;   // n x nb: Y(q, qd, qdd)
  Eigen::VectorXd rates_;       // Q (eq. 3.11)
};

}  // namespace tauguard::calibration
