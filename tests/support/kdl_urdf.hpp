// orocos KDL's rigid-body dynamics of a URDF read straight from the document (urdfdom
// and KDL only, the way kdl_parser builds a KDL::Tree): every link a segment with its own
// inertia, fixed joints as KDL's fixed joints, branches as branches. Nothing here goes
// through tauguard's importer (formats/robot/load_urdf.cpp), so comparing a model derived
// from the importer's description with this checks the importer's chain choice, frames and
// fixed-joint merging as well as the derivation.
#pragma once

#include <Eigen/Dense>
#include <kdl/tree.hpp>
#include <map>
#include <string>
#include <vector>

namespace tauguard::test {

class UrdfKdlTree {
 public:
  // The subtree below `base_link` of the URDF document `xml`. `joints` orders q: the tree's
  // moving joints must be exactly these (std::invalid_argument otherwise, naming them).
  UrdfKdlTree(const std::string& xml, const std::string& base_link, const std::vector<std::string>& joints,
              const Eigen::Vector3d& gravity);
  // tau(q, qd, qdd) by KDL's tree recursive Newton-Euler (TreeIdSolver_RNE).
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd) const;
  Eigen::VectorXd gravity(const Eigen::VectorXd& q) const;   // tau(q, 0, 0)
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const;  // column k: tau(q, 0, e_k) - g(q)
  int segments() const { return static_cast<int>(tree_.getNrOfSegments()); }

 private:
  KDL::Tree tree_;
  Eigen::Vector3d gravity_;
  std::vector<unsigned> q_index_;  // q_index_[i]: KDL's q number of joints[i]
};

}  // namespace tauguard::test
