// orocos KDL as the independent reference for tauguard's derived model: the same robot
// description turned into a KDL::Chain, and KDL's solvers for M, C qd, g, tau, poses and
// Jacobians. Nothing here shares code with codegen/dynamics.
#pragma once

#include <Eigen/Dense>
#include <kdl/chain.hpp>

#include "tauguard/formats/robot/description.hpp"

namespace tauguard::test {

KDL::Chain to_kdl_chain(const robot::RobotDescription& robot);

class KdlReference {
 public:
  explicit KdlReference(const robot::RobotDescription& robot);
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const;
  Eigen::VectorXd coriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;  // C(q, qd) qd
  Eigen::VectorXd gravity(const Eigen::VectorXd& q) const;
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd) const;
  Eigen::Matrix4d link_pose(const Eigen::VectorXd& q, int link) const;
  Eigen::MatrixXd link_jacobian(const Eigen::VectorXd& q, int link) const;  // 6 x n, [v; w]

 private:
  KDL::Chain chain_;
  Eigen::Vector3d gravity_;
  int n_;
};

}  // namespace tauguard::test
