#include "support/kdl_reference.hpp"

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <stdexcept>

namespace tauguard::test {
namespace {

KDL::Frame frame(const robot::Transform& t) {
  const auto& R = t.R;
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(t.p.x(), t.p.y(), t.p.z()));
}

KDL::JntArray jnt(const Eigen::VectorXd& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  a.data = v;
  return a;
}

void check(int rc, const char* what) {
  if (rc < 0) throw std::runtime_error(std::string("KDL ") + what + " failed with code " + std::to_string(rc));
}

}  // namespace

KDL::Chain to_kdl_chain(const robot::RobotDescription& r) {
  KDL::Chain chain;
  for (int i = 0; i < r.dof(); ++i) {
    const auto& j = r.joints[static_cast<std::size_t>(i)];
    const auto& l = r.links[static_cast<std::size_t>(i)];
    // A KDL joint rotates about a line through `origin` (segment-base coordinates) and the
    // segment's tip frame at q = 0 is f_tip: T(q) = Rot(line, q) * f_tip, which equals
    // pre * Rot(axis, q) * post with origin = pre.p and the axis in base coordinates.
    const Eigen::Vector3d axis = j.pre.R * j.axis;
    const KDL::Joint joint(j.name, KDL::Vector(j.pre.p.x(), j.pre.p.y(), j.pre.p.z()),
                           KDL::Vector(axis.x(), axis.y(), axis.z()), KDL::Joint::RotAxis, 1.0, 0.0,
                           l.rotor_inertia);
    const auto& I = l.inertia_com;
    const KDL::RigidBodyInertia inertia(l.mass, KDL::Vector(l.com.x(), l.com.y(), l.com.z()),
                                        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    chain.addSegment(KDL::Segment(l.name, joint, frame(j.pre * j.post), inertia));
  }
  return chain;
}

KdlReference::KdlReference(const robot::RobotDescription& robot)
    : chain_(to_kdl_chain(robot)), gravity_(robot.gravity), n_(robot.dof()) {
  if (!robot.known_zero.empty()) {
    throw std::invalid_argument("KdlReference: KDL cannot apply a known-zero pattern; compare the pattern-free model");
  }
}

Eigen::MatrixXd KdlReference::mass_matrix(const Eigen::VectorXd& q) const {
  KDL::ChainDynParam dyn(chain_, KDL::Vector(gravity_.x(), gravity_.y(), gravity_.z()));
  KDL::JntSpaceInertiaMatrix H(static_cast<unsigned>(n_));
  check(dyn.JntToMass(jnt(q), H), "JntToMass");
  return H.data;
}

Eigen::VectorXd KdlReference::coriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  KDL::ChainDynParam dyn(chain_, KDL::Vector(gravity_.x(), gravity_.y(), gravity_.z()));
  KDL::JntArray c(static_cast<unsigned>(n_));
  check(dyn.JntToCoriolis(jnt(q), jnt(qd), c), "JntToCoriolis");
  return c.data;
}

Eigen::VectorXd KdlReference::gravity(const Eigen::VectorXd& q) const {
  KDL::ChainDynParam dyn(chain_, KDL::Vector(gravity_.x(), gravity_.y(), gravity_.z()));
  KDL::JntArray g(static_cast<unsigned>(n_));
  check(dyn.JntToGravity(jnt(q), g), "JntToGravity");
  return g.data;
}

Eigen::VectorXd KdlReference::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                               const Eigen::VectorXd& qdd) const {
  KDL::ChainIdSolver_RNE rne(chain_, KDL::Vector(gravity_.x(), gravity_.y(), gravity_.z()));
  KDL::JntArray tau(static_cast<unsigned>(n_));
  KDL::Wrenches none(chain_.getNrOfSegments(), KDL::Wrench::Zero());
  check(rne.CartToJnt(jnt(q), jnt(qd), jnt(qdd), none, tau), "ChainIdSolver_RNE");
  return tau.data;
}

Eigen::Matrix4d KdlReference::link_pose(const Eigen::VectorXd& q, int link) const {
  KDL::ChainFkSolverPos_recursive fk(chain_);
  KDL::Frame f;
  check(fk.JntToCart(jnt(q), f, link + 1), "ChainFkSolverPos_recursive");
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) T(a, b) = f.M(a, b);
    T(a, 3) = f.p(a);
  }
  return T;
}

Eigen::MatrixXd KdlReference::link_jacobian(const Eigen::VectorXd& q, int link) const {
  KDL::ChainJntToJacSolver js(chain_);
  KDL::Jacobian J(static_cast<unsigned>(n_));
  J.data.setZero();
  check(js.JntToJac(jnt(q), J, link + 1), "ChainJntToJacSolver");
  return J.data;
}

}  // namespace tauguard::test
