#include "tauguard/host_sim/plant/friction.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tauguard/firmware/detector/sigmoid.hpp"

namespace tauguard::sim {

double lugre_stribeck(const robot::LuGre& p, double v) {
  return p.coulomb + (p.stiction - p.coulomb) * std::exp(-std::abs(v) / p.stribeck_velocity);
}

double lugre_rate(const robot::LuGre& p, double v) { return p.sigma0 * std::abs(v) / lugre_stribeck(p, v); }

double lugre_steady_torque(const robot::LuGre& p, double v) {
  const double sign = v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0);
  return lugre_stribeck(p, v) * sign + p.sigma2 * v;
}

double coulomb_regularised(double coulomb_pos, double coulomb_neg, double qd, double eps) {
  // Each direction has its own level; both branches are 0 at qd = 0, so the torque is
  // continuous (its slope jumps from |C-|/eps to C+/eps, harmless for RK4).
  const double level = qd >= 0 ? coulomb_pos : -coulomb_neg;
  return level * std::tanh(qd / eps);
}

namespace {

void check_lugre(const robot::LuGre& p, const std::string& joint) {
  auto bad = [&](const char* field, double v, const char* rule) {
    throw std::invalid_argument("JointFriction: joint '" + joint + "' lugre." + field + " = " + std::to_string(v) +
                                " must be " + rule);
  };
  if (!(p.sigma0 > 0)) bad("sigma0", p.sigma0, "> 0");
  if (!(p.sigma1 >= 0)) bad("sigma1", p.sigma1, ">= 0");
  if (!(p.sigma2 >= 0)) bad("sigma2", p.sigma2, ">= 0");
  if (!(p.coulomb > 0)) bad("coulomb", p.coulomb, "> 0");
  if (!(p.stiction >= p.coulomb)) bad("stiction", p.stiction, ">= coulomb");
  if (!(p.stribeck_velocity > 0)) bad("stribeck_velocity", p.stribeck_velocity, "> 0");
}

}  // namespace

JointFriction::JointFriction(const robot::RobotDescription& robot, const FrictionOptions& options)
    : enabled_(options.enabled) {
  if (!(options.coulomb_velocity_eps > 0) || !std::isfinite(options.coulomb_velocity_eps)) {
    throw std::invalid_argument("FrictionOptions.coulomb_velocity_eps = " +
                                std::to_string(options.coulomb_velocity_eps) + " rad/s must be finite and > 0");
  }
  joints_.resize(robot.joints.size());
  for (std::size_t i = 0; i < robot.joints.size(); ++i) {
    const auto& f = robot.joints[i].friction;
    Joint& j = joints_[i];
    j.coulomb_pos = f.coulomb_pos;
    j.coulomb_neg = f.coulomb_neg;
    j.viscous = f.viscous;
    j.eps = options.coulomb_velocity_eps;
    if (f.lugre && options.use_lugre) {
      check_lugre(*f.lugre, robot.joints[i].name);
      j.lugre = true;
      j.lugre_params = *f.lugre;
    }
    if (f.sigmoid && options.use_sigmoid) {
      // The description's validate() has checked phi1 >= 0, phi2 > 0 and that LuGre is absent.
      j.sigmoid = true;
      j.sigmoid_params = *f.sigmoid;
    }
  }
}

void JointFriction::raise_coulomb_velocity_eps(int joint, double eps) {
  Joint& j = joints_[static_cast<std::size_t>(joint)];
  if (eps > j.eps) j.eps = eps;
}

double JointFriction::max_slope(int joint) const {
  const Joint& j = joints_[static_cast<std::size_t>(joint)];
  if (!enabled_) return 0;
  if (j.lugre) return j.lugre_params.sigma1 + j.lugre_params.sigma2;
  if (j.sigmoid) return j.sigmoid_params.phi1 * j.sigmoid_params.phi2 / 4;
  return std::max(j.coulomb_pos, -j.coulomb_neg) / j.eps + j.viscous;
}

void JointFriction::evaluate(const Vec& qd, const Vec& z, Vec& tau, Vec& zdot) const {
  const int n = dof();
  tau.setZero(n);
  zdot.setZero(n);
  if (!enabled_) return;
  for (int i = 0; i < n; ++i) {
    const Joint& j = joints_[static_cast<std::size_t>(i)];
    const double v = qd(i);
    if (j.lugre) {
      const robot::LuGre& p = j.lugre_params;
      zdot(i) = v - lugre_rate(p, v) * z(i);
      tau(i) = p.sigma0 * z(i) + p.sigma1 * zdot(i) + p.sigma2 * v;
    } else if (j.sigmoid) {
      const robot::Sigmoid& p = j.sigmoid_params;
      tau(i) = detector::sigmoid_friction(p.phi1, p.phi2, p.phi3, v);
    } else {
      tau(i) = coulomb_regularised(j.coulomb_pos, j.coulomb_neg, v, j.eps) + j.viscous * v;
    }
  }
}

}  // namespace tauguard::sim
