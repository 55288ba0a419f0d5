// A run's per-cycle signals kept for the plots: time, and per joint the residual each family
// watches, that family's band, and the true external joint torque. Decimated as it is
// recorded (every `stride`-th cycle) so that an hour-long run stays small; the scorer, not
// the trace, sees every cycle.
#pragma once

#include <array>
#include <vector>

#include "tauguard/host_sim/scene/score.hpp"

namespace tauguard::sim {

struct TraceSample {
  double t = 0;
  // Per joint j (up to 8): the three residuals r, r_s, tau_c; the band of every family;
  // the true external torque.
  std::array<float, 8> r{}, r_s{}, tau_c{}, tau_ext{};
  std::array<std::array<float, 8>, detector::kNumFamilies> lower{}, upper{};
};

class Trace {
 public:
  explicit Trace(int dof = 0, int stride = 1) : dof_(dof), stride_(stride < 1 ? 1 : stride) {}
  // True for the cycles that are recorded.
  bool wants(unsigned long long cycle) const { return cycle % static_cast<unsigned long long>(stride_) == 0; }
  void add(const TraceSample& s) { samples_.push_back(s); }
  int dof() const { return dof_; }
  int stride() const { return stride_; }
  const std::vector<TraceSample>& samples() const { return samples_; }

 private:
  int dof_;
  int stride_;
  std::vector<TraceSample> samples_;
};

// Which residual a family watches: 0 r (eq. 4.4), 1 r_s (eq. 4.9), 2 tau_c (eq. 3.16).
int family_residual(int family);
const char* residual_name(int residual);

}  // namespace tauguard::sim
