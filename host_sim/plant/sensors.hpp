// What the controller and the detector get to see of the true plant: quantised encoders,
// a joint torque sensor with bias, Gaussian noise and hysteresis, and the motor drive that
// clips the commanded torque to the limit (with optional current-measurement noise).
// Every random source is a std::mt19937_64 seeded from the options: the same seed gives
// the same readings, run after run.
#pragma once

#include <cstdint>
#include <optional>
#include <random>

#include "tauguard/formats/common/vectors.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::sim {

struct EncoderOptions {
  // Counts per revolution of the joint (link side); readings round to the nearest count.
  // 2^20 = 1048576 counts: 6.0e-6 rad per count. 0 turns quantisation off.
  double counts_per_revolution = 1048576.0;
};

// Round `angle` (rad) to the nearest multiple of 2 pi / counts_per_revolution.
double quantise_angle(double angle, double counts_per_revolution);

struct TorqueSensorOptions {
  bool enabled = true;  // false: the Measurement has no tau_s (a robot without torque sensors)
  // Per joint, N m; empty means 0 for every joint.
  Vec bias;
  Vec noise_stddev;      // Gaussian white noise, one draw per joint per reading
  // Play (backlash) hysteresis of total width w: the output follows the input only once
  // the input has moved w/2 past it, y_k = clamp(y_{k-1}, x_k - w/2, x_k + w/2). A reversal
  // of the load thus leaves the reading w behind, like the torsion-bar sensor's friction.
  Vec hysteresis_width;
  std::uint64_t seed = 1;
};

struct MotorOptions {
  bool clip_to_limit = true;  // deliver clamp(command, -torque limit, +torque limit)
  Vec current_noise_stddev;   // N m, noise of the *measured* motor torque only; empty = none
  std::uint64_t seed = 2;
};

class TorqueSensor {
 public:
  TorqueSensor() = default;
  TorqueSensor(int dof, const TorqueSensorOptions& options);
  bool enabled() const { return enabled_; }
  // One reading of the true joint torque tau_J: hysteresis, then bias, then noise.
  Vec read(const Vec& tau_J);
  // Restart the hysteresis at `tau_J` (no play offset) and the noise sequence at the seed.
  void reset(const Vec& tau_J);

 private:
  bool enabled_ = true;
  Vec bias_, noise_, width_, play_state_;
  bool primed_ = false;
  std::uint64_t seed_ = 1;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

class MotorDrive {
 public:
  MotorDrive() = default;
  MotorDrive(const robot::RobotDescription& robot, const MotorOptions& options);
  // The torque the motors really deliver for a command (the plant's input).
  Vec deliver(const Vec& command) const;
  // The motor torque as the drive measures it (delivered + current noise).
  Vec measure(const Vec& delivered);
  void reset();

 private:
  bool clip_ = true;
  Vec limit_, noise_;
  std::uint64_t seed_ = 2;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// Per-joint option vectors: empty means `fill` for every joint, otherwise the size must be
// `dof` and every entry finite and >= 0; throws std::invalid_argument naming `field`.
Vec per_joint(const Vec& v, int dof, double fill, const char* field, bool allow_negative = false);

}  // namespace tauguard::sim
