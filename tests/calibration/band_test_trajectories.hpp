// Trajectories with closed-form derivatives for the band tests: a sinusoid and a constant
// velocity, per joint, defined for every t (the tests compare in steady state, also past
// duration()).
#pragma once

#include <cmath>
#include <vector>

#include "tauguard/formats/trajectory/trajectory.hpp"

namespace tauguard::calibration::band::testing {

// q_j(t) = offset_j + amplitude_j sin(2 pi f t).
class SineTrajectory final : public sim::Trajectory {
 public:
  SineTrajectory(std::vector<double> offset, std::vector<double> amplitude, double f_hz, double duration)
      : offset_(std::move(offset)), amplitude_(std::move(amplitude)), w_(2 * M_PI * f_hz), duration_(duration) {}
  sim::Reference at(double t) const override {
    const int n = dof();
    sim::Reference r{sim::Vec(n), sim::Vec(n), sim::Vec(n)};
    for (int j = 0; j < n; ++j) {
      const double a = amplitude_[static_cast<std::size_t>(j)];
      r.q(j) = offset_[static_cast<std::size_t>(j)] + a * std::sin(w_ * t);
      r.qd(j) = a * w_ * std::cos(w_ * t);
      r.qdd(j) = -a * w_ * w_ * std::sin(w_ * t);
    }
    return r;
  }
  double duration() const override { return duration_; }
  int dof() const override { return static_cast<int>(offset_.size()); }

 private:
  std::vector<double> offset_, amplitude_;
  double w_, duration_;
};

// q_j(t) = start_j + velocity_j t.
class ConstantVelocityTrajectory final : public sim::Trajectory {
 public:
  ConstantVelocityTrajectory(std::vector<double> start, std::vector<double> velocity, double duration)
      : start_(std::move(start)), velocity_(std::move(velocity)), duration_(duration) {}
  sim::Reference at(double t) const override {
    const int n = dof();
    sim::Reference r{sim::Vec(n), sim::Vec(n), sim::Vec::Zero(n)};
    for (int j = 0; j < n; ++j) {
      r.q(j) = start_[static_cast<std::size_t>(j)] + velocity_[static_cast<std::size_t>(j)] * t;
      r.qd(j) = velocity_[static_cast<std::size_t>(j)];
    }
    return r;
  }
  double duration() const override { return duration_; }
  int dof() const override { return static_cast<int>(start_.size()); }

 private:
  std::vector<double> start_, velocity_;
  double duration_;
};

}  // namespace tauguard::calibration::band::testing
