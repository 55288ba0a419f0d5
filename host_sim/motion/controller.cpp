#include "tauguard/host_sim/motion/controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tauguard/formats/common/text.hpp"

namespace tauguard::sim {

namespace {

const std::string kWho = "PidController: ";

void check_vector(const Vec& v, const char* name, Eigen::Index n, bool strictly_positive) {
  if (v.size() != n)
    throw std::invalid_argument(kWho + name + " has " + std::to_string(v.size()) + " joints, gains.kp has " +
                                std::to_string(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const bool ok = std::isfinite(v[i]) && (strictly_positive ? v[i] > 0 : v[i] >= 0);
    if (!ok)
      throw std::invalid_argument(kWho + name + "[" + std::to_string(i) + "] = " + format_number(v[i]) +
                                  (strictly_positive ? " must be positive" : " must be >= 0"));
  }
}

void check_model_output(const Vec& v, const char* name, Eigen::Index n) {
  if (v.size() != n)
    throw std::invalid_argument(kWho + name + " returned " + std::to_string(v.size()) + " values for " +
                                std::to_string(n) + " joints");
}

}  // namespace

PidController::PidController(ControllerConfig config) : config_(std::move(config)) {
  const Eigen::Index n = config_.gains.kp.size();
  if (n < 1 || n > kMaxDof)
    throw std::invalid_argument(kWho + "gains.kp has " + std::to_string(n) + " joints (1.." +
                                std::to_string(kMaxDof) + " allowed)");
  check_vector(config_.gains.kp, "gains.kp", n, false);
  check_vector(config_.gains.ki, "gains.ki", n, false);
  check_vector(config_.gains.kd, "gains.kd", n, false);
  if (!(config_.period > 0) || !std::isfinite(config_.period))
    throw std::invalid_argument(kWho + "period = " + format_number(config_.period) + " s must be positive");
  check_vector(config_.torque_limit, "torque_limit", n, true);
  if (config_.integral_limit.size() == 0) config_.integral_limit = config_.torque_limit;
  check_vector(config_.integral_limit, "integral_limit", n, false);
  integral_ = Vec::Zero(n);
  saturated_.setConstant(n, false);
}

void PidController::reset() {
  integral_.setZero();
  saturated_.setConstant(false);
}

Vec PidController::update(const Reference& ref, const Vec& q, const Vec& qd_est) {
  const Eigen::Index n = integral_.size();
  if (ref.q.size() != n || ref.qd.size() != n || ref.qdd.size() != n || q.size() != n || qd_est.size() != n)
    throw std::invalid_argument(kWho + "update() with vectors of the wrong size (the controller has " +
                                std::to_string(n) + " joints)");
  const PidGains& g = config_.gains;
  const Vec e = ref.q - q;
  Vec tau = Vec::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (g.ki[i] > 0) {
      const double bound = config_.integral_limit[i] / g.ki[i];
      integral_[i] = std::clamp(integral_[i] + config_.period * e[i], -bound, bound);
    } else {
      integral_[i] = 0;  // no integral action: keep no state that could surprise a later gain change
    }
    tau[i] = g.kp[i] * e[i] + g.ki[i] * integral_[i] + g.kd[i] * (ref.qd[i] - qd_est[i]);
  }
  if (config_.gravity) {
    const Vec gq = config_.gravity(q);
    check_model_output(gq, "gravity", n);
    tau += gq;
  }
  if (config_.friction) {
    const Vec f = config_.friction(ref.qd);
    check_model_output(f, "friction", n);
    tau += f;
  }
  if (config_.inertia) {
    const Mat M = config_.inertia(q);
    if (M.rows() != n || M.cols() != n)
      throw std::invalid_argument(kWho + "inertia returned a " + std::to_string(M.rows()) + " x " +
                                  std::to_string(M.cols()) + " matrix for " + std::to_string(n) + " joints");
    tau += M * ref.qdd;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lim = config_.torque_limit[i];
    saturated_[i] = std::abs(tau[i]) > lim;
    tau[i] = std::clamp(tau[i], -lim, lim);
  }
  return tau;
}

}  // namespace tauguard::sim
