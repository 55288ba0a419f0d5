#include "support/kdl_urdf.hpp"

#include <urdf_parser/urdf_parser.h>

#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <stdexcept>

namespace tauguard::test {
namespace {

KDL::Frame frame(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

// The link's inertia in its own frame. URDF gives the inertia tensor about the centre of
// mass in the axes of <inertial><origin>; KDL wants it in the link's axes, so it is turned
// by the origin's rotation (KDL's Rotation * RigidBodyInertia, with zero mass and COM so that
// the result is the rotated tensor alone).
KDL::RigidBodyInertia inertia(const urdf::Link& link) {
  if (!link.inertial) return KDL::RigidBodyInertia::Zero();
  const urdf::Inertial& in = *link.inertial;
  const KDL::Frame origin = frame(in.origin);
  const KDL::RotationalInertia principal_axes(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz);
  const KDL::RigidBodyInertia turned = origin.M * KDL::RigidBodyInertia(0, KDL::Vector::Zero(), principal_axes);
  return KDL::RigidBodyInertia(in.mass, origin.p, turned.getRotationalInertia());
}

KDL::Joint joint(const urdf::Joint& j) {
  const KDL::Frame origin = frame(j.parent_to_joint_origin_transform);
  switch (j.type) {
    case urdf::Joint::FIXED:
      return KDL::Joint(j.name, KDL::Joint::Fixed);
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      // KDL's joint axis is in the parent segment's frame, through the joint origin.
      return KDL::Joint(j.name, origin.p, origin.M * KDL::Vector(j.axis.x, j.axis.y, j.axis.z), KDL::Joint::RotAxis);
    default:
      throw std::invalid_argument("UrdfKdlTree: joint '" + j.name + "' is neither fixed nor revolute");
  }
}

KDL::JntArray jnt(const Eigen::VectorXd& v, const std::vector<unsigned>& index, unsigned size) {
  KDL::JntArray a(size);
  for (std::size_t i = 0; i < index.size(); ++i) a(index[i]) = v(static_cast<Eigen::Index>(i));
  return a;
}

}  // namespace

UrdfKdlTree::UrdfKdlTree(const std::string& xml, const std::string& base_link, const std::vector<std::string>& joints,
                         const Eigen::Vector3d& gravity)
    : tree_(base_link), gravity_(gravity) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw std::invalid_argument("UrdfKdlTree: not a URDF document");
  const urdf::LinkConstSharedPtr base = model->getLink(base_link);
  if (!base) throw std::invalid_argument("UrdfKdlTree: no link '" + base_link + "'");
  // Breadth first from the base: a segment is added after its parent.
  std::vector<urdf::LinkConstSharedPtr> todo{base};
  for (std::size_t k = 0; k < todo.size(); ++k) {
    const urdf::Link& parent = *todo[k];
    for (std::size_t c = 0; c < parent.child_joints.size(); ++c) {
      const urdf::Joint& j = *parent.child_joints[c];
      const urdf::LinkConstSharedPtr child = parent.child_links[c];
      const KDL::Segment segment(child->name, joint(j), frame(j.parent_to_joint_origin_transform), inertia(*child));
      if (!tree_.addSegment(segment, parent.name)) {
        throw std::invalid_argument("UrdfKdlTree: cannot add " + child->name);
      }
      todo.push_back(child);
    }
  }
  if (tree_.getNrOfJoints() != joints.size()) {
    throw std::invalid_argument("UrdfKdlTree: the tree below '" + base_link + "' has " +
                                std::to_string(tree_.getNrOfJoints()) + " moving joints, " +
                                std::to_string(joints.size()) + " were named");
  }
  for (const std::string& name : joints) {
    bool found = false;
    for (const auto& [segment_name, element] : tree_.getSegments()) {
      const KDL::Segment& s = GetTreeElementSegment(element);
      if (s.getJoint().getName() == name && s.getJoint().getType() != KDL::Joint::Fixed) {
        q_index_.push_back(GetTreeElementQNr(element));
        found = true;
      }
    }
    if (!found) throw std::invalid_argument("UrdfKdlTree: no moving joint '" + name + "' below '" + base_link + "'");
  }
}

Eigen::VectorXd UrdfKdlTree::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                              const Eigen::VectorXd& qdd) const {
  const unsigned nj = tree_.getNrOfJoints();
  KDL::TreeIdSolver_RNE rne(tree_, KDL::Vector(gravity_.x(), gravity_.y(), gravity_.z()));
  KDL::JntArray tau(nj);
  const int rc = rne.CartToJnt(jnt(q, q_index_, nj), jnt(qd, q_index_, nj), jnt(qdd, q_index_, nj),
                               KDL::WrenchMap(), tau);
  if (rc < 0) throw std::runtime_error("KDL TreeIdSolver_RNE failed with code " + std::to_string(rc));
  Eigen::VectorXd out(static_cast<Eigen::Index>(q_index_.size()));
  for (std::size_t i = 0; i < q_index_.size(); ++i) out(static_cast<Eigen::Index>(i)) = tau(q_index_[i]);
  return out;
}

Eigen::VectorXd UrdfKdlTree::gravity(const Eigen::VectorXd& q) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  return inverse_dynamics(q, zero, zero);
}

Eigen::MatrixXd UrdfKdlTree::mass_matrix(const Eigen::VectorXd& q) const {
  const Eigen::Index n = q.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd g = gravity(q);
  Eigen::MatrixXd M(n, n);
  for (Eigen::Index k = 0; k < n; ++k) M.col(k) = inverse_dynamics(q, zero, Eigen::VectorXd::Unit(n, k)) - g;
  return M;
}

}  // namespace tauguard::test
