// Finite Fourier series per joint, the periodic excitation of Swevers, Ganseman, Tukel,
// De Schutter and Van Brussel, "Optimal robot excitation and identification", IEEE
// Transactions on Robotics and Automation 13(5), 1997 (the thesis's reference [7]):
//   qd_j(t)  = sum_l  a_jl cos(l w t) + b_jl sin(l w t)
//   q_j(t)   = q0_j + sum_l  a_jl / (l w) sin(l w t) - b_jl / (l w) (cos(l w t) - 1)
//   qdd_j(t) = sum_l -a_jl l w sin(l w t) + b_jl l w cos(l w t)
// with w = 2 pi f, l = 1..L. Written so that q_j(0) = q0_j; the coefficients must give
// qd(0) = 0 and qdd(0) = 0 (sum_l a_jl = 0 and sum_l l b_jl = 0), so that the motion starts
// and, after a whole number of periods, ends at rest at q0 and the hold outside
// [0, duration] joins it smoothly. The constructor refuses coefficients that do not.
#pragma once

#include <vector>

#include "tauguard/formats/trajectory/trajectory.hpp"

namespace tauguard::sim {

struct FourierOptions {
  double base_frequency_hz = 0.1;  // f: the period is 1 / f
  int periods = 1;                 // the duration is periods / f
  Vec q0;                          // rad, the start (and end) of every joint
  // a[j][l - 1], b[j][l - 1]: rad/s, the same number of harmonics L for every joint.
  std::vector<std::vector<double>> a, b;
};

class FourierTrajectory final : public Trajectory {
 public:
  // std::invalid_argument for a non-positive frequency or period count, mismatched sizes,
  // or coefficients without qd(0) = qdd(0) = 0 (to 1e-9 of their scale).
  explicit FourierTrajectory(FourierOptions o);
  Reference at(double t) const override;
  double duration() const override { return duration_; }
  int dof() const override { return static_cast<int>(o_.q0.size()); }
  const FourierOptions& options() const { return o_; }
  int harmonics() const { return o_.a.empty() ? 0 : static_cast<int>(o_.a[0].size()); }

 private:
  FourierOptions o_;
  double w_ = 0, duration_ = 0;
};

// The coefficients with the start-at-rest conditions imposed: a_j1 and b_j1 replaced so that
// sum_l a_jl = 0 and sum_l l b_jl = 0 (the free ones are l = 2..L; L >= 2).
void impose_rest_at_start(std::vector<std::vector<double>>& a, std::vector<std::vector<double>>& b);

}  // namespace tauguard::sim
