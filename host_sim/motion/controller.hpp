// The joint controller of the simulated robots: PID (or PD, ki = 0) on the position error
// with model-based compensation, as in the thesis's Chapter 5 ("PID controller with gravity
// and friction compensation"):
//
//   tau = Kp e + Ki I + Kd (qd_ref - qd_est) + g_hat(q) + tau_fr_hat(qd_ref) [+ M_hat(q) qdd_ref]
//
// with e = q_ref - q. It is discrete at the control period T: each update() advances the
// integral by the rectangle rule I_k = I_{k-1} + T e_k (the current error counts in the
// current output), then clamps I so that |Ki I| <= integral_limit (anti-windup: the integral
// can never ask for more than that torque, however long the error lasts), and clamps the
// output to the joint torque limits.
//
// The controller is pure apart from the integral: the caller passes the measured q and a
// velocity estimate qd_est (e.g. a finite difference of the encoder), and supplies the model
// terms as functions (the nominal model of the scene; the controller does not depend on the
// plant). g_hat and M_hat are evaluated at the measured q, tau_fr_hat at qd_ref: friction
// compensation at the measured velocity would feed encoder noise and the sign flips of the
// Coulomb term near zero velocity back into the torque. The inertia feed-forward is off
// unless `inertia` is given (the thesis's controllers have none).
#pragma once

#include <functional>

#include "tauguard/formats/common/vectors.hpp"
#include "tauguard/host_sim/motion/gains.hpp"
#include "tauguard/formats/trajectory/trajectory.hpp"

namespace tauguard::sim {

struct ControllerConfig {
  PidGains gains;
  double period = 0;     // s, > 0
  Vec torque_limit;      // N m per joint, > 0: output clamped to [-limit, limit]
  Vec integral_limit;    // N m per joint, >= 0: |Ki I| clamp. Empty: the torque limits
  std::function<Vec(const Vec& q)> gravity;          // g_hat(q), N m. Empty: no compensation
  std::function<Vec(const Vec& qd)> friction;        // tau_fr_hat(qd), N m. Empty: none
  std::function<Mat(const Vec& q)> inertia;          // M_hat(q). Empty: no feed-forward
};

class PidController {
 public:
  // Throws std::invalid_argument naming the wrong field (sizes, signs, period).
  explicit PidController(ControllerConfig config);

  // One control period: returns the clamped torque command and advances the integral.
  Vec update(const Reference& ref, const Vec& q, const Vec& qd_est);
  void reset();  // integral to zero

  const Vec& integral() const { return integral_; }  // rad s
  // Per joint, whether the last output was clamped to the torque limit.
  const Eigen::Array<bool, Eigen::Dynamic, 1, 0, kMaxDof, 1>& saturated() const { return saturated_; }
  int dof() const { return config_.gains.dof(); }
  const ControllerConfig& config() const { return config_; }

 private:
  ControllerConfig config_;
  Vec integral_;
  Eigen::Array<bool, Eigen::Dynamic, 1, 0, kMaxDof, 1> saturated_;
};

}  // namespace tauguard::sim
