#include "tauguard/host_sim/plant/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tauguard::sim {

double quantise_angle(double angle, double counts_per_revolution) {
  if (counts_per_revolution <= 0) return angle;
  const double step = 2.0 * std::numbers::pi / counts_per_revolution;
  return std::round(angle / step) * step;
}

Vec per_joint(const Vec& v, int dof, double fill, const char* field, bool allow_negative) {
  if (v.size() == 0) return Vec::Constant(dof, fill);
  if (v.size() != dof) {
    throw std::invalid_argument(std::string(field) + " has size " + std::to_string(v.size()) + ", expected " +
                                std::to_string(dof) + " (one per joint) or 0 (default)");
  }
  for (int i = 0; i < dof; ++i) {
    if (!std::isfinite(v(i)) || (!allow_negative && v(i) < 0)) {
      throw std::invalid_argument(std::string(field) + "[" + std::to_string(i) + "] = " + std::to_string(v(i)) +
                                  (allow_negative ? " must be finite" : " must be finite and >= 0"));
    }
  }
  return v;
}

TorqueSensor::TorqueSensor(int dof, const TorqueSensorOptions& o)
    : enabled_(o.enabled),
      bias_(per_joint(o.bias, dof, 0.0, "TorqueSensorOptions.bias", true)),
      noise_(per_joint(o.noise_stddev, dof, 0.0, "TorqueSensorOptions.noise_stddev")),
      width_(per_joint(o.hysteresis_width, dof, 0.0, "TorqueSensorOptions.hysteresis_width")),
      play_state_(Vec::Zero(dof)),
      seed_(o.seed),
      rng_(o.seed) {}

void TorqueSensor::reset(const Vec& tau_J) {
  play_state_ = tau_J;
  primed_ = true;
  rng_.seed(seed_);
  normal_.reset();
}

Vec TorqueSensor::read(const Vec& tau_J) {
  if (!primed_) reset(tau_J);
  const int n = static_cast<int>(tau_J.size());
  Vec y(n);
  for (int i = 0; i < n; ++i) {
    const double h = 0.5 * width_(i);
    play_state_(i) = std::clamp(play_state_(i), tau_J(i) - h, tau_J(i) + h);
    // Draw for every joint, even at zero noise, so that one joint's setting never shifts
    // another joint's noise sequence.
    const double e = normal_(rng_);
    y(i) = play_state_(i) + bias_(i) + noise_(i) * e;
  }
  return y;
}

MotorDrive::MotorDrive(const robot::RobotDescription& robot, const MotorOptions& o)
    : clip_(o.clip_to_limit),
      limit_(robot.dof()),
      noise_(per_joint(o.current_noise_stddev, robot.dof(), 0.0, "MotorOptions.current_noise_stddev")),
      seed_(o.seed),
      rng_(o.seed) {
  for (int i = 0; i < robot.dof(); ++i) {
    const double l = robot.joints[static_cast<std::size_t>(i)].limits.torque;
    // A description without a torque limit (0) is not clipped.
    limit_(i) = l > 0 ? l : std::numeric_limits<double>::infinity();
  }
}

Vec MotorDrive::deliver(const Vec& command) const {
  if (command.size() != limit_.size()) {
    throw std::invalid_argument("MotorDrive: tau_command has size " + std::to_string(command.size()) + ", expected " +
                                std::to_string(limit_.size()));
  }
  for (int i = 0; i < command.size(); ++i) {
    if (!std::isfinite(command(i))) {
      throw std::invalid_argument("MotorDrive: tau_command[" + std::to_string(i) + "] = " +
                                  std::to_string(command(i)) + " is not finite");
    }
  }
  if (!clip_) return command;
  return command.cwiseMax(-limit_).cwiseMin(limit_);
}

Vec MotorDrive::measure(const Vec& delivered) {
  Vec y(delivered.size());
  for (int i = 0; i < delivered.size(); ++i) y(i) = delivered(i) + noise_(i) * normal_(rng_);
  return y;
}

void MotorDrive::reset() {
  rng_.seed(seed_);
  normal_.reset();
}

}  // namespace tauguard::sim
