#include "tauguard/host_sim/scene/model_error.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>

namespace tauguard::sim {

robot::RobotDescription with_model_error(const robot::RobotDescription& nominal, double inertial, double friction,
                                         std::uint64_t seed) {
  if (!(inertial >= 0 && inertial < 1)) throw std::invalid_argument("model error: inertial fraction must be in [0, 1)");
  if (!(friction >= 0 && friction < 1)) throw std::invalid_argument("model error: friction fraction must be in [0, 1)");
  robot::RobotDescription r = nominal;
  // A stream of its own (seed mixed with a constant), so that the sensors' noise, seeded
  // from the same scene seed, is not correlated with the model error.
  std::mt19937_64 rng(seed ^ 0x6d6f64656c657272ull);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto factor = [&](double e) { return 1.0 + e * u(rng); };
  for (auto& l : r.links) {
    l.mass *= factor(inertial);
    l.com *= factor(inertial);
    l.inertia_com *= factor(inertial);
    l.rotor_inertia *= factor(inertial);
  }
  for (auto& j : r.joints) {
    auto& f = j.friction;
    const double c = factor(friction);
    f.coulomb_pos *= c;
    f.coulomb_neg *= factor(friction);
    f.viscous *= factor(friction);
    if (f.lugre) {
      f.lugre->sigma0 *= factor(friction);
      f.lugre->sigma1 *= factor(friction);
      f.lugre->sigma2 *= factor(friction);
      f.lugre->coulomb *= factor(friction);
      f.lugre->stiction = std::max(f.lugre->stiction * factor(friction), f.lugre->coulomb);
      f.lugre->stribeck_velocity *= factor(friction);
    }
    // Drawn only for joints that have a sigmoid, so the other robots' streams are unchanged.
    if (f.sigmoid) {
      f.sigmoid->phi1 *= factor(friction);
      f.sigmoid->phi2 *= factor(friction);
      f.sigmoid->phi3 *= factor(friction);
    }
  }
  r.name = nominal.name + "_true";
  return r;
}

}  // namespace tauguard::sim
