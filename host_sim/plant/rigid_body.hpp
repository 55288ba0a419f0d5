// The true rigid-body dynamics of a serial chain of revolute joints, written directly on
// Eigen from a robot description (independent of KDL and of the generated tauguard model,
// so that the detector is tested against a plant that shares no code with it).
//
// Frames: joint i's transform is T_i(q) = pre_i * Rot(axis_i, q_i) * post_i and link i moves
// with joint i (formats/robot/description.hpp). Internally every body uses the joint frame
// *after* the rotation ("body frame" = pre_i * Rot(axis_i, q_i) relative to the previous
// link frame): there the motion subspace is the constant S_i = [axis_i; 0], and the link's
// inertia (moved through post_i once, at construction) is constant too.
//
// Rotor inertia Ia_i is a joint-space term: it adds Ia_i qdd_i to tau_i (the convention of
// KDL's joint inertia and of the generated model) and Ia_i to the diagonal of M.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "tauguard/formats/common/vectors.hpp"
#include "tauguard/host_sim/plant/spatial.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::sim {

class RigidBody {
 public:
  explicit RigidBody(const robot::RobotDescription& robot);

  int dof() const { return n_; }
  const Eigen::Vector3d& gravity_vector() const { return gravity_; }  // base frame, m/s^2

  // tau = M(q) qdd + C(q, qd) qd + g(q), M including Ia: recursive Newton-Euler.
  Vec inverse_dynamics(const Vec& q, const Vec& qd, const Vec& qdd) const;
  // qdd = (M + Ia)^-1 (tau - C qd - g): Featherstone's articulated-body algorithm, O(n),
  // fixed-size 6x6 blocks on the stack, no heap.
  Vec forward_dynamics(const Vec& q, const Vec& qd, const Vec& tau) const;
  // M(q) including the rotor inertias on its diagonal (composite rigid body algorithm).
  Mat mass_matrix(const Vec& q) const;
  Vec gravity(const Vec& q) const;                   // g(q)
  Vec coriolis(const Vec& q, const Vec& qd) const;   // C(q, qd) qd
  // 1/2 sum v_i' I_i v_i + 1/2 sum Ia_i qd_i^2 (= 1/2 qd' M qd).
  double kinetic_energy(const Vec& q, const Vec& qd) const;
  // -sum m_i g.c_i (c_i the centre of mass in the base frame): with gravity (0,0,-9.81) it
  // is m 9.81 z, so that kinetic + potential is conserved by the free motion.
  double potential_energy(const Vec& q) const;

  // Kinematics for contacts. `link` is 0-based (link i moves with joint i); points are in
  // that link's frame, results in the base frame.
  Eigen::Isometry3d link_pose(const Vec& q, int link) const;
  Eigen::Vector3d point_position(const Vec& q, int link, const Eigen::Vector3d& p_in_link) const;
  Eigen::Vector3d point_velocity(const Vec& q, const Vec& qd, int link, const Eigen::Vector3d& p_in_link) const;
  // Linear-velocity Jacobian of the point (3 x n, zero columns beyond `link`): its velocity
  // is J qd and a force F (base coordinates) applied there produces tau = J' F.
  PointJacobian point_jacobian(const Vec& q, int link, const Eigen::Vector3d& p_in_link) const;

  // A copy of `robot` with a point mass rigidly attached to its last link at `p_in_link`
  // (last link's frame): the link's mass, centre of mass and inertia about the new centre
  // of mass are combined (parallel-axis theorem). E.g. the PUMA scene's 2.86 kg shaft.
  static robot::RobotDescription with_payload(const robot::RobotDescription& robot, double mass,
                                              const Eigen::Vector3d& p_in_link);

 private:
  struct Body {
    Eigen::Matrix3d fixed_R;   // previous body frame -> this joint's frame before rotation
    Eigen::Vector3d fixed_p;   //   (post_{i-1} * pre_i; pre_0 for the first joint)
    Eigen::Vector3d axis;      // joint axis, unit, in the body frame
    Eigen::Matrix3d post_R;    // body frame -> link frame (post_i)
    Eigen::Vector3d post_p;
    spatial::Mat6 inertia;     // spatial inertia about the body-frame origin
    double mass = 0;
    Eigen::Vector3d com;       // centre of mass in the body frame
    double rotor_inertia = 0;
  };

  // Transform from the parent body frame to body i's frame at joint angle qi.
  spatial::Transform joint_transform(int i, double qi) const;
  // Body frames in the base frame, up to and including `last`.
  void body_poses(const Vec& q, int last, Eigen::Matrix3d* R, Eigen::Vector3d* p) const;
  void check_size(const Vec& v, const char* name) const;
  void check_link(int link) const;

  int n_ = 0;
  std::vector<Body> bodies_;  // sized at construction; never resized after
  Eigen::Vector3d gravity_;
};

}  // namespace tauguard::sim
