// Deterministic pseudo-random states inside a robot's limits. The generator output is
// turned into doubles by hand (not std::uniform_real_distribution, whose algorithm is
// implementation-defined), so generated files are identical on every host.
#pragma once

#include <random>
#include <vector>

#include "tauguard/formats/robot/description.hpp"

namespace tauguard::dynamics {

class StateSampler {
 public:
  explicit StateSampler(unsigned long long seed) : rng_(seed) {}
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }
  // [q, qd, qdd] with q inside the position limits and rates inside +-limits.
  std::vector<double> state(const robot::RobotDescription& r) {
    std::vector<double> x(static_cast<std::size_t>(3 * r.dof()));
    for (int i = 0; i < r.dof(); ++i) {
      const auto& l = r.joints[static_cast<std::size_t>(i)].limits;
      x[static_cast<std::size_t>(i)] = uniform(l.position_min, l.position_max);
      x[static_cast<std::size_t>(r.dof() + i)] = uniform(-l.velocity, l.velocity);
      x[static_cast<std::size_t>(2 * r.dof() + i)] = uniform(-l.acceleration, l.acceleration);
    }
    return x;
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace tauguard::dynamics
