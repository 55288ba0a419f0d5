// Eq. 3.28's integrand computed without codegen/dynamics, for checking the metric: KDL's
// M(q), C(q, qd) qd, g(q) and inverse dynamics (tests/support/kdl_reference) stand in for
// the regressor pieces and the base regressor.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "tauguard/formats/robot/description.hpp"

namespace tauguard::test {

// sum_k |Y_kj(q) theta| B_Q[k] per joint, with Q in the documented order
// [qdd_1..qdd_n; qd_i qd_k (i < k, i major); qd_1^2..qd_n^2; 1]: Y_k(q) theta is column i of
// M(q) for qdd_i, C(q, e_i) e_i for qd_i^2, C(q, e_i + e_k)(e_i + e_k) minus those two for
// qd_i qd_k, and g(q) for the constant.
Eigen::VectorXd reference_q_term(const robot::RobotDescription& robot, const Eigen::VectorXd& q,
                                 const std::vector<double>& b_q);

// The base regressor Y(q, qd, qdd) column by column: column p is d tau / d theta_c for the
// classical parameter c = independent[p] (the one base parameter p keeps), taken as the
// difference of KDL's inverse dynamics with theta_c raised by 1 (tau is linear in theta).
// Needs a description without known zeros and with positive link masses.
Eigen::MatrixXd reference_base_regressor(const robot::RobotDescription& robot, const std::vector<int>& independent,
                                         const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                         const Eigen::VectorXd& qdd);

// sum_p |Y_jp| B_Theta[p] per joint.
Eigen::VectorXd reference_theta_term(const Eigen::MatrixXd& regressor, const std::vector<double>& b_theta);

}  // namespace tauguard::test
