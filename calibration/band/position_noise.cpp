#include "tauguard/calibration/band/position_noise.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tauguard::calibration::band {

void check_noise_model(const NoiseModel& m) {
  if (!std::isfinite(m.counts_per_rev) || m.counts_per_rev < 0) {
    throw std::invalid_argument("encoder counts per revolution must be finite and >= 0 (0: none), got " +
                                std::to_string(m.counts_per_rev));
  }
  if (!std::isfinite(m.sigma) || m.sigma < 0) {
    throw std::invalid_argument("noise sigma must be finite and >= 0 rad, got " + std::to_string(m.sigma));
  }
}

PositionNoise::PositionNoise(const NoiseModel& m) : m_(m), rng_(m.seed) {
  check_noise_model(m);
  if (m.counts_per_rev > 0) step_ = 2.0 * std::numbers::pi / m.counts_per_rev;
}

double PositionNoise::gaussian() {
  if (have_spare_) {
    have_spare_ = false;
    return spare_;
  }
  // u1 in (0, 1]: log(u1) finite. 53 random bits per uniform.
  constexpr double kScale = 1.0 / 9007199254740992.0;  // 2^-53
  const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * kScale;
  const double u2 = static_cast<double>(rng_() >> 11) * kScale;
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * std::numbers::pi * u2);
  have_spare_ = true;
  return r * std::cos(2.0 * std::numbers::pi * u2);
}

double PositionNoise::measure(double q) {
  double v = q;
  if (m_.sigma > 0) v += m_.sigma * gaussian();
  if (step_ > 0) v = std::round(v / step_) * step_;
  return v;
}

}  // namespace tauguard::calibration::band
