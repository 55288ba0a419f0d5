#include "tauguard/formats/trajectory/quintic.hpp"

#include <algorithm>
#include <cmath>

namespace tauguard::sim {

Blend quintic_blend(double u) {
  u = std::clamp(u, 0.0, 1.0);
  const double u2 = u * u, u3 = u2 * u;
  return {u3 * (10.0 - 15.0 * u + 6.0 * u2), 30.0 * u2 * (1.0 - 2.0 * u + u2),
          60.0 * u * (1.0 - 3.0 * u + 2.0 * u2)};
}

double quintic_blend_integral(double u) {
  u = std::clamp(u, 0.0, 1.0);
  const double u4 = u * u * u * u;
  return u4 * (2.5 - 3.0 * u + u * u);
}

ScalarMotion rest_to_rest_quintic(double q0, double q1, double T, double t) {
  if (t <= 0.0) return {q0, 0.0, 0.0};
  if (t >= T) return {q1, 0.0, 0.0};
  const Blend b = quintic_blend(t / T);
  const double d = q1 - q0;
  return {q0 + d * b.s, d * b.ds / T, d * b.dds / (T * T)};
}

double quintic_peak_velocity(double distance, double T) { return 15.0 * std::abs(distance) / (8.0 * T); }

double quintic_peak_acceleration(double distance, double T) {
  return 10.0 * std::abs(distance) / (std::sqrt(3.0) * T * T);
}

double quintic_min_duration(double distance, double v_max, double a_max) {
  const double d = std::abs(distance);
  return std::max(15.0 * d / (8.0 * v_max), std::sqrt(10.0 * d / (std::sqrt(3.0) * a_max)));
}

}  // namespace tauguard::sim
