#include "tauguard/formats/trajectory/limit_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "tauguard/formats/common/text.hpp"

namespace tauguard::sim {

namespace {
std::string deg(double rad) { return format_number(rad * 180.0 / std::numbers::pi) + " deg"; }
}  // namespace

LimitReport check_limits(const Trajectory& trajectory, const std::vector<robot::JointLimits>& limits,
                         double dt) {
  const int n = trajectory.dof();
  if (static_cast<int>(limits.size()) != n)
    throw std::invalid_argument("check_limits: trajectory has " + std::to_string(n) + " joints, limits " +
                                std::to_string(limits.size()));
  if (!(dt > 0)) throw std::invalid_argument("check_limits: dt = " + format_number(dt) + " s must be positive");
  LimitReport report;
  report.joints.resize(static_cast<std::size_t>(n));
  for (auto& j : report.joints) {
    j.q_min = std::numeric_limits<double>::infinity();
    j.q_max = -j.q_min;
  }
  const double T = trajectory.duration();
  const auto steps = static_cast<long>(std::ceil(T / dt));
  for (long k = 0; k <= steps; ++k) {
    const Reference r = trajectory.at(std::min(T, static_cast<double>(k) * dt));
    for (int i = 0; i < n; ++i) {
      auto& j = report.joints[static_cast<std::size_t>(i)];
      j.q_min = std::min(j.q_min, r.q[i]);
      j.q_max = std::max(j.q_max, r.q[i]);
      j.qd_peak = std::max(j.qd_peak, std::abs(r.qd[i]));
      j.qdd_peak = std::max(j.qdd_peak, std::abs(r.qdd[i]));
    }
  }
  for (int i = 0; i < n; ++i) {
    auto& j = report.joints[static_cast<std::size_t>(i)];
    const auto& l = limits[static_cast<std::size_t>(i)];
    const std::string who = "joint " + std::to_string(i + 1) + ": ";
    j.position_ok = j.q_min >= l.position_min && j.q_max <= l.position_max;
    if (!j.position_ok)
      report.violations.push_back(who + "position range [" + deg(j.q_min) + ", " + deg(j.q_max) +
                                  "] exceeds the limits [" + deg(l.position_min) + ", " + deg(l.position_max) + "]");
    j.velocity_ok = j.qd_peak <= l.velocity;
    if (!j.velocity_ok)
      report.violations.push_back(who + "peak velocity " + format_number(j.qd_peak) + " rad/s exceeds the limit " +
                                  format_number(l.velocity) + " rad/s");
    j.acceleration_ok = j.qdd_peak <= l.acceleration;
    if (!j.acceleration_ok)
      report.violations.push_back(who + "peak acceleration " + format_number(j.qdd_peak) +
                                  " rad/s^2 exceeds the limit " + format_number(l.acceleration) + " rad/s^2");
  }
  return report;
}

}  // namespace tauguard::sim
