#include "tauguard/host_sim/plant/rigid_body.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tauguard::sim {

using spatial::Mat6;
using spatial::Vec6;

namespace {

// Spatial acceleration of the base: the gravity trick of RNEA/ABA (a_0 = -g) gives every
// body the gravitational load without a separate pass.
Vec6 base_acceleration(const Eigen::Vector3d& g) {
  Vec6 a;
  a.head<3>().setZero();
  a.tail<3>() = -g;
  return a;
}

// S = [axis; 0] in the body frame, so S' f and S qd reduce to 3-vector operations.
double project(const Eigen::Vector3d& axis, const Vec6& f) { return axis.dot(f.head<3>()); }
Vec6 along(const Eigen::Vector3d& axis, double s) {
  Vec6 m;
  m.head<3>() = axis * s;
  m.tail<3>().setZero();
  return m;
}

}  // namespace

RigidBody::RigidBody(const robot::RobotDescription& robot) : n_(robot.dof()), gravity_(robot.gravity) {
  if (n_ < 1 || n_ > kMaxDof) {
    throw std::invalid_argument("RigidBody: robot '" + robot.name + "' has " + std::to_string(n_) +
                                " joints; host_sim supports 1 to " + std::to_string(kMaxDof));
  }
  if (robot.links.size() != robot.joints.size()) {
    throw std::invalid_argument("RigidBody: robot '" + robot.name + "' has " + std::to_string(robot.links.size()) +
                                " links for " + std::to_string(n_) + " joints");
  }
  bodies_.resize(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i) {
    const auto& j = robot.joints[static_cast<std::size_t>(i)];
    const auto& l = robot.links[static_cast<std::size_t>(i)];
    Body& b = bodies_[static_cast<std::size_t>(i)];
    robot::Transform fixed = j.pre;
    if (i > 0) fixed = robot.joints[static_cast<std::size_t>(i - 1)].post * j.pre;
    b.fixed_R = fixed.R;
    b.fixed_p = fixed.p;
    b.axis = j.axis.normalized();
    b.post_R = j.post.R;
    b.post_p = j.post.p;
    // The link's inertial data are in the link frame = body frame * post.
    b.mass = l.mass;
    b.com = j.post.R * l.com + j.post.p;
    b.inertia = spatial::inertia(l.mass, b.com, j.post.R * l.inertia_com * j.post.R.transpose());
    b.rotor_inertia = l.rotor_inertia;
  }
}

void RigidBody::check_size(const Vec& v, const char* name) const {
  if (v.size() != n_) {
    throw std::invalid_argument(std::string("RigidBody: ") + name + " has size " + std::to_string(v.size()) +
                                ", expected " + std::to_string(n_));
  }
}

void RigidBody::check_link(int link) const {
  if (link < 0 || link >= n_) {
    throw std::invalid_argument("RigidBody: link " + std::to_string(link) + " out of range [0, " +
                                std::to_string(n_ - 1) + "]");
  }
}

spatial::Transform RigidBody::joint_transform(int i, double qi) const {
  const Body& b = bodies_[static_cast<std::size_t>(i)];
  spatial::Transform X;
  // Child axes in the parent: R = fixed_R * Rot(axis, q); the origin does not move with q.
  X.E = (b.fixed_R * spatial::axis_rotation(b.axis, qi)).transpose();
  X.r = b.fixed_p;
  return X;
}

Vec RigidBody::inverse_dynamics(const Vec& q, const Vec& qd, const Vec& qdd) const {
  check_size(q, "q");
  check_size(qd, "qd");
  check_size(qdd, "qdd");
  std::array<spatial::Transform, kMaxDof> X;
  std::array<Vec6, kMaxDof> f;
  Vec6 v = Vec6::Zero();
  Vec6 a = base_acceleration(gravity_);
  for (int i = 0; i < n_; ++i) {
    const Body& b = bodies_[static_cast<std::size_t>(i)];
    X[i] = joint_transform(i, q(i));
    const Vec6 vJ = along(b.axis, qd(i));
    v = X[i].motion(v) + vJ;
    a = X[i].motion(a) + along(b.axis, qdd(i)) + spatial::cross_motion(v, vJ);
    f[i] = b.inertia * a + spatial::cross_force(v, b.inertia * v);
  }
  Vec tau(n_);
  for (int i = n_ - 1; i >= 0; --i) {
    const Body& b = bodies_[static_cast<std::size_t>(i)];
    tau(i) = project(b.axis, f[i]) + b.rotor_inertia * qdd(i);
    if (i > 0) f[i - 1] += X[i].force_to_parent(f[i]);
  }
  return tau;
}

Vec RigidBody::forward_dynamics(const Vec& q, const Vec& qd, const Vec& tau) const {
  check_size(q, "q");
  check_size(qd, "qd");
  check_size(tau, "tau");
  std::array<spatial::Transform, kMaxDof> X;
  std::array<Vec6, kMaxDof> c;    // velocity-product acceleration v x S qd
  std::array<Mat6, kMaxDof> IA;   // articulated inertia
  std::array<Vec6, kMaxDof> pA;   // articulated bias force
  std::array<Vec6, kMaxDof> U;    // IA S
  std::array<double, kMaxDof> D;  // S' IA S + Ia
  std::array<double, kMaxDof> u;  // tau - S' pA

  // Pass 1 (base to tip): velocities and the rigid-body terms.
  Vec6 v = Vec6::Zero();
  for (int i = 0; i < n_; ++i) {
    const Body& b = bodies_[static_cast<std::size_t>(i)];
    X[i] = joint_transform(i, q(i));
    const Vec6 vJ = along(b.axis, qd(i));
    v = X[i].motion(v) + vJ;
    c[i] = spatial::cross_motion(v, vJ);
    IA[i] = b.inertia;
    pA[i] = spatial::cross_force(v, b.inertia * v);
  }
  // Pass 2 (tip to base): articulated inertias. The rotor inertia is added to D_i only: it
  // is a joint-space inertia that the joint's own torque accelerates, not part of the body.
  for (int i = n_ - 1; i >= 0; --i) {
    const Body& b = bodies_[static_cast<std::size_t>(i)];
    U[i] = IA[i].leftCols<3>() * b.axis;
    D[i] = b.axis.dot(U[i].head<3>()) + b.rotor_inertia;
    u[i] = tau(i) - project(b.axis, pA[i]);
    if (i > 0) {
      const Mat6 Ia = IA[i] - U[i] * U[i].transpose() / D[i];
      const Vec6 pa = pA[i] + Ia * c[i] + U[i] * (u[i] / D[i]);
      IA[i - 1] += X[i].inertia_to_parent(Ia);
      pA[i - 1] += X[i].force_to_parent(pa);
    }
  }
  // Pass 3 (base to tip): accelerations.
  Vec qdd(n_);
  Vec6 a = base_acceleration(gravity_);
  for (int i = 0; i < n_; ++i) {
    const Body& b = bodies_[static_cast<std::size_t>(i)];
    a = X[i].motion(a) + c[i];
    qdd(i) = (u[i] - U[i].dot(a)) / D[i];
    a += along(b.axis, qdd(i));
  }
  return qdd;
}

Mat RigidBody::mass_matrix(const Vec& q) const {
  check_size(q, "q");
  std::array<spatial::Transform, kMaxDof> X;
  std::array<Mat6, kMaxDof> Ic;  // composite inertia of body i and all bodies after it
  for (int i = 0; i < n_; ++i) {
    X[i] = joint_transform(i, q(i));
    Ic[i] = bodies_[static_cast<std::size_t>(i)].inertia;
  }
  for (int i = n_ - 1; i > 0; --i) {
    Ic[i - 1] += X[i].inertia_to_parent(Ic[i]);
  }
  Mat H(n_, n_);
  for (int i = 0; i < n_; ++i) {
    const Body& b = bodies_[static_cast<std::size_t>(i)];
    Vec6 F = Ic[i].leftCols<3>() * b.axis;
    H(i, i) = project(b.axis, F) + b.rotor_inertia;
    for (int j = i; j > 0; --j) {
      F = X[j].force_to_parent(F);
      H(i, j - 1) = H(j - 1, i) = project(bodies_[static_cast<std::size_t>(j - 1)].axis, F);
    }
  }
  return H;
}

Vec RigidBody::gravity(const Vec& q) const {
  const Vec zero = Vec::Zero(n_);
  return inverse_dynamics(q, zero, zero);
}

Vec RigidBody::coriolis(const Vec& q, const Vec& qd) const {
  const Vec zero = Vec::Zero(n_);
  return inverse_dynamics(q, qd, zero) - gravity(q);
}

double RigidBody::kinetic_energy(const Vec& q, const Vec& qd) const {
  check_size(q, "q");
  check_size(qd, "qd");
  double T = 0;
  Vec6 v = Vec6::Zero();
  for (int i = 0; i < n_; ++i) {
    const Body& b = bodies_[static_cast<std::size_t>(i)];
    v = joint_transform(i, q(i)).motion(v) + along(b.axis, qd(i));
    T += 0.5 * v.dot(b.inertia * v) + 0.5 * b.rotor_inertia * qd(i) * qd(i);
  }
  return T;
}

void RigidBody::body_poses(const Vec& q, int last, Eigen::Matrix3d* R, Eigen::Vector3d* p) const {
  Eigen::Matrix3d Rp = Eigen::Matrix3d::Identity();
  Eigen::Vector3d pp = Eigen::Vector3d::Zero();
  for (int i = 0; i <= last; ++i) {
    const Body& b = bodies_[static_cast<std::size_t>(i)];
    p[i] = pp + Rp * b.fixed_p;
    R[i] = Rp * b.fixed_R * spatial::axis_rotation(b.axis, q(i));
    // The next body's fixed transform (post_i * pre_{i+1}) is relative to this body frame,
    // so the chain continues from it.
    Rp = R[i];
    pp = p[i];
  }
}

double RigidBody::potential_energy(const Vec& q) const {
  check_size(q, "q");
  std::array<Eigen::Matrix3d, kMaxDof> R;
  std::array<Eigen::Vector3d, kMaxDof> p;
  body_poses(q, n_ - 1, R.data(), p.data());
  double V = 0;
  for (int i = 0; i < n_; ++i) {
    const Body& b = bodies_[static_cast<std::size_t>(i)];
    V -= b.mass * gravity_.dot(p[i] + R[i] * b.com);
  }
  return V;
}

Eigen::Isometry3d RigidBody::link_pose(const Vec& q, int link) const {
  check_size(q, "q");
  check_link(link);
  std::array<Eigen::Matrix3d, kMaxDof> R;
  std::array<Eigen::Vector3d, kMaxDof> p;
  body_poses(q, link, R.data(), p.data());
  const Body& b = bodies_[static_cast<std::size_t>(link)];
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R[link] * b.post_R;
  T.translation() = p[link] + R[link] * b.post_p;
  return T;
}

Eigen::Vector3d RigidBody::point_position(const Vec& q, int link, const Eigen::Vector3d& p_in_link) const {
  return link_pose(q, link) * p_in_link;
}

PointJacobian RigidBody::point_jacobian(const Vec& q, int link, const Eigen::Vector3d& p_in_link) const {
  check_size(q, "q");
  check_link(link);
  std::array<Eigen::Matrix3d, kMaxDof> R;
  std::array<Eigen::Vector3d, kMaxDof> p;
  body_poses(q, link, R.data(), p.data());
  const Body& last = bodies_[static_cast<std::size_t>(link)];
  const Eigen::Vector3d x = p[link] + R[link] * (last.post_R * p_in_link + last.post_p);
  PointJacobian J = PointJacobian::Zero(3, n_);
  // Joint j turns about the line through its body-frame origin along R_j axis_j: the point
  // moves with (R_j axis_j) x (x - o_j) per unit qd_j.
  for (int j = 0; j <= link; ++j) {
    const Eigen::Vector3d w = R[j] * bodies_[static_cast<std::size_t>(j)].axis;
    J.col(j) = w.cross(x - p[j]);
  }
  return J;
}

Eigen::Vector3d RigidBody::point_velocity(const Vec& q, const Vec& qd, int link,
                                          const Eigen::Vector3d& p_in_link) const {
  check_size(qd, "qd");
  return point_jacobian(q, link, p_in_link) * qd;
}

robot::RobotDescription RigidBody::with_payload(const robot::RobotDescription& robot, double mass,
                                                const Eigen::Vector3d& p_in_link) {
  if (!(mass >= 0) || !std::isfinite(mass)) {
    throw std::invalid_argument("RigidBody::with_payload: mass " + std::to_string(mass) +
                                " kg must be finite and >= 0");
  }
  if (robot.links.empty()) throw std::invalid_argument("RigidBody::with_payload: robot '" + robot.name + "' has no links");
  robot::RobotDescription out = robot;
  robot::Link& l = out.links.back();
  const double m = l.mass + mass;
  if (m <= 0) return out;
  const Eigen::Vector3d c = (l.mass * l.com + mass * p_in_link) / m;
  // Both parts' inertia about the new centre of mass (parallel-axis theorem).
  auto shift = [](double mi, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mi * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  l.inertia_com = l.inertia_com + shift(l.mass, l.com - c) + shift(mass, p_in_link - c);
  l.mass = m;
  l.com = c;
  // The payload is a rigid body now; a structural zero pattern no longer applies.
  if (!out.known_zero.empty()) out.known_zero.back().fill(false);
  return out;
}

}  // namespace tauguard::sim
