// Test support for the detector: parameters for the shipped robots built from their
// descriptions, smooth reference trajectories, and the closed-form responses of the
// first-order lag K_I/(s + K_I) the observers must reproduce.
#pragma once

#include <cmath>
#include <memory>

#include "tauguard/firmware/detector/arith.hpp"
#include "tauguard/firmware/detector/parameters.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::test {

// Observer gains K_I, sample time, limits and friction from the description; module
// velocity and acceleration (the exact state), no family enabled. Heap-allocated:
// Parameters holds the velocity tables (tens of kB).
template <int N>
std::unique_ptr<detector::Parameters<N>> base_parameters_for(const robot::RobotDescription& robot, double sample_time,
                                                            double observer_gain) {
  auto p = std::make_unique<detector::Parameters<N>>();
  p->sample_time = sample_time;
  p->use_module_velocity = true;
  p->use_module_acceleration = true;
  for (int j = 0; j < N; ++j) {
    const robot::JointLimits& l = robot.joints[j].limits;
    p->observer_gain[j] = observer_gain;
    p->position_min[j] = l.position_min - 0.05;
    p->position_max[j] = l.position_max + 0.05;
    p->motor_torque_max[j] = 3 * l.torque;
    p->sensor_torque_max[j] = 3 * l.torque;
    p->velocity_max[j] = l.velocity;
    p->acceleration_max[j] = l.acceleration;
  }
  return p;
}

// The benchmarks' load (tests/benchmarks/bench_detector.cpp, bench_step.cpp): every family on
// every joint (the model-based one if asked), with bands that a benchmark's motion keeps
// inside, so that the step does all its work every cycle.
template <int N>
void enable_every_family(detector::Parameters<N>& p, bool model_based = true) {
  using detector::kNumFamilies;
  for (int j = 0; j < N; ++j) {
    for (int f = 0; f < kNumFamilies; ++f) p.enabled[f][j] = model_based || f != int(detector::Family::kModelBased);
    p.constant_beta[j] = p.constant_sensor_beta[j] = 1.0;
    p.model_band_constant[j] = 0.5;
    for (int b = 0; b < detector::kMaxVelocityBins; ++b) {
      p.velocity_table[j].lower[b] = p.velocity_sensor_table[j].lower[b] = -1;
      p.velocity_table[j].upper[b] = p.velocity_sensor_table[j].upper[b] = 1;
    }
    p.tv_alpha[j] = 1.0;
    p.tv_gamma[j] = 0.01;
    p.tv_lwr_variant[j] = true;
    p.tv_lwr_c[j] = 0.1;
  }
}

// q_j(t) = c_j + a_j sin(w_j t + ph_j): smooth, inside the joint limits, velocity and
// acceleration known exactly.
struct SineTrajectory {
  double c[8] = {}, a[8] = {}, w[8] = {}, ph[8] = {};
  double q(int j, double t) const { return c[j] + a[j] * std::sin(w[j] * t + ph[j]); }
  double qd(int j, double t) const { return a[j] * w[j] * std::cos(w[j] * t + ph[j]); }
  double qdd(int j, double t) const { return -a[j] * w[j] * w[j] * std::sin(w[j] * t + ph[j]); }
  // The state of all N joints at t.
  template <int N>
  void state(double t, double (&q_)[N], double (&qd_)[N], double (&qdd_)[N]) const {
    for (int j = 0; j < N; ++j) {
      q_[j] = q(j, t);
      qd_[j] = qd(j, t);
      qdd_[j] = qdd(j, t);
    }
  }
};

// K_I/(s + K_I) applied to a step of height h at t0 (zero before), at time t.
inline double lag_step(double k, double h, double t0, double t) { return t < t0 ? 0.0 : h * (1.0 - std::exp(-k * (t - t0))); }

// K_I/(s + K_I) applied to h sin(w t) switched on at t = 0 (zero initial state).
inline double lag_sine(double k, double h, double w, double t) {
  return h * k / (k * k + w * w) * (k * std::sin(w * t) - w * std::cos(w * t) + w * std::exp(-k * t));
}

template <class Arith>
double to_double(typename Arith::Signal s) {
  if constexpr (Arith::kIsFixed) {
    return std::ldexp(static_cast<double>(s.raw), -Arith::kSignalFrac);
  } else {
    return s;
  }
}

}  // namespace tauguard::test
