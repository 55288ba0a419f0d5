// The TRUE plant's joint friction (what the detector's friction model tries to match).
//
// Per joint, one of:
//  * Coulomb + viscous: tau = C(qd) tanh(qd / v_eps) + viscous qd, with the asymmetric
//    levels C = coulomb_pos for qd > 0 and |coulomb_neg| for qd < 0 (thesis eq. 2.7, 2.8).
//    tanh regularises the jump at qd = 0 so that an explicit integrator can step through
//    it; below ~v_eps the joint creeps (a smooth stand-in for sticking, not real stiction).
//  * LuGre (thesis eq. 5.4), for the joints whose description has a `lugre` block:
//      zdot = qd - sigma0 |qd| z / s(qd),   tau = sigma0 z + sigma1 zdot + sigma2 qd,
//      s(qd) = F_c + (F_s - F_c) exp(-|qd| / v_s)   (the thesis's exp(-alpha |qd|), alpha = 1/v_s).
//    The bristle deflection z is a state of the plant, integrated with q and qd; LuGre
//    sticks (z acts as a stiff spring sigma0 below stiction), so no regularisation is needed.
//  * Gaz et al.'s sigmoid, for the joints whose description has a `sigmoid` block:
//      tau = phi1 / (1 + exp(-phi2 (qd + phi3))) - phi1 / (1 + exp(-phi2 phi3)),
//    evaluated by detector::sigmoid_friction, the function the detector's double twin
//    calls (one formula for the plant and the model of it). It is smooth, with its largest
//    slope phi1 phi2 / 4 at qd = -phi3, so it needs no regularisation either.
// All torques are link-side, N m; velocities rad/s.
#pragma once

#include <vector>

#include "tauguard/formats/common/vectors.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::sim {

struct FrictionOptions {
  bool enabled = true;       // false: no friction at all (energy tests, ideal plant)
  bool use_lugre = true;     // false: LuGre joints fall back to their Coulomb + viscous data
  bool use_sigmoid = true;   // false: sigmoid joints fall back to their Coulomb + viscous data
  // Regularisation velocity of the Coulomb tanh, rad/s. 0.01 rad/s (0.57 deg/s) is below
  // what the detector can resolve: a 2^20-count encoder differentiated over 1 ms gives
  // 6e-3 rad/s per count. The Plant raises it per joint where the sub-step would make the
  // tanh's slope C/v_eps unstable (see Plant, README.md).
  double coulomb_velocity_eps = 0.01;
};

// Thesis eq. 5.4c: s(v) = F_c + (F_s - F_c) exp(-|v| / v_s).
double lugre_stribeck(const robot::LuGre& p, double v);
// sigma0 |v| / s(v), the bristle relaxation rate at velocity v (1/s).
double lugre_rate(const robot::LuGre& p, double v);
// Steady state at constant velocity v: z = s(v) sign(v) / sigma0, tau = s(v) sign(v) + sigma2 v.
double lugre_steady_torque(const robot::LuGre& p, double v);
// C(qd) tanh(qd / eps) with the asymmetric levels (coulomb_neg <= 0).
double coulomb_regularised(double coulomb_pos, double coulomb_neg, double qd, double eps);

class JointFriction {
 public:
  JointFriction() = default;
  JointFriction(const robot::RobotDescription& robot, const FrictionOptions& options);

  int dof() const { return static_cast<int>(joints_.size()); }
  bool enabled() const { return enabled_; }
  bool is_lugre(int joint) const { return joints_[static_cast<std::size_t>(joint)].lugre; }
  bool is_sigmoid(int joint) const { return joints_[static_cast<std::size_t>(joint)].sigmoid; }
  double coulomb_velocity_eps(int joint) const { return joints_[static_cast<std::size_t>(joint)].eps; }
  // Raise joint's regularisation velocity to at least `eps` (used by the Plant's stability bound).
  void raise_coulomb_velocity_eps(int joint, double eps);
  // Largest d tau / d qd of the joint's friction (for stability bounds): the Coulomb tanh's
  // plus viscous, LuGre's sigma1 + sigma2, or the sigmoid's phi1 phi2 / 4.
  double max_slope(int joint) const;
  const robot::LuGre& lugre(int joint) const { return joints_[static_cast<std::size_t>(joint)].lugre_params; }
  const robot::Sigmoid& sigmoid(int joint) const { return joints_[static_cast<std::size_t>(joint)].sigmoid_params; }

  // Friction torque opposing motion (add it on the left of M qdd + ... = tau) and the
  // bristle-state derivative (zero for non-LuGre joints) for velocities qd and states z.
  void evaluate(const Vec& qd, const Vec& z, Vec& tau, Vec& zdot) const;

 private:
  struct Joint {
    double coulomb_pos = 0, coulomb_neg = 0, viscous = 0, eps = 0.01;
    bool lugre = false;
    robot::LuGre lugre_params;
    bool sigmoid = false;
    robot::Sigmoid sigmoid_params;
  };
  bool enabled_ = true;
  std::vector<Joint> joints_;
};

}  // namespace tauguard::sim
