#include "tauguard/identification/friction/friction_points.hpp"

#include <cmath>
#include <stdexcept>

namespace tauguard::identification {

std::vector<FrictionPoint> sweep_friction_points(const RobotModel& robot, const Samples& s, int joint,
                                                 const PlateauDetection& o) {
  const int n = s.dof;
  if (joint < 0 || joint >= n) throw std::invalid_argument("sweep friction: joint " + std::to_string(joint + 1) + " out of range");
  const double dt = s.count() > 1 ? s.t[1] - s.t[0] : 0.0;
  const int min_len = dt > 0 ? std::max(2, static_cast<int>(std::ceil(o.min_duration_s / dt))) : 2;
  std::vector<FrictionPoint> out;
  std::vector<double> id(static_cast<std::size_t>(n));
  const auto qd = [&](int k) { return s.qd[static_cast<std::size_t>(k * n + joint)]; };
  int k = 0;
  while (k < s.count()) {
    const double v0 = qd(k);
    if (std::abs(v0) < o.min_speed) {
      ++k;
      continue;
    }
    int e = k + 1;
    while (e < s.count() && std::abs(qd(e) - v0) <= o.velocity_tolerance * std::abs(v0)) ++e;
    if (e - k >= min_len) {
      FrictionPoint p;
      for (int i = k; i < e; ++i) {
        const std::size_t at = static_cast<std::size_t>(i * n);
        robot.inverse_dynamics(s.q.data() + at, s.qd.data() + at, s.qdd.data() + at, id.data());
        p.velocity += qd(i);
        p.torque += s.tau[at + static_cast<std::size_t>(joint)] - id[static_cast<std::size_t>(joint)];
      }
      p.samples = e - k;
      p.velocity /= p.samples;
      p.torque /= p.samples;
      out.push_back(p);
    }
    k = e;
  }
  return out;
}

}  // namespace tauguard::identification
