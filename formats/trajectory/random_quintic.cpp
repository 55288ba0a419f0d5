#include "tauguard/formats/trajectory/random_quintic.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "tauguard/formats/trajectory/quintic.hpp"
#include "tauguard/formats/common/text.hpp"

namespace tauguard::sim {

namespace {

const std::string kWho = "RandomQuinticTrajectory: ";

// Uniform in [0, 1) from the top 53 bits. Not std::uniform_real_distribution: its algorithm
// is left to the library, while mt19937_64's output is fixed by the standard, so this keeps
// a seed's trajectory the same on every standard library.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct Range {
  double lo, hi;
};

void check_options(const std::vector<robot::JointLimits>& limits, const RandomQuinticOptions& o) {
  const int n = static_cast<int>(limits.size());
  if (n < 1 || n > kMaxDof)
    throw std::invalid_argument(kWho + "limits for " + std::to_string(n) + " joints (1.." +
                                std::to_string(kMaxDof) + " allowed)");
  if (!(o.duration > 0) || !std::isfinite(o.duration))
    throw std::invalid_argument(kWho + "duration = " + format_number(o.duration) + " s must be positive");
  if (!(o.speed_fraction > 0 && o.speed_fraction <= 1))
    throw std::invalid_argument(kWho + "speed_fraction = " + format_number(o.speed_fraction) +
                                " must be in (0, 1]");
  if (!(o.margin >= 0) || !std::isfinite(o.margin))
    throw std::invalid_argument(kWho + "margin = " + format_number(o.margin) + " rad must be >= 0");
  if (!(o.min_segment > 0) || !std::isfinite(o.min_segment))
    throw std::invalid_argument(kWho + "min_segment = " + format_number(o.min_segment) + " s must be positive");
  if (o.start.size() != 0 && o.start.size() != n)
    throw std::invalid_argument(kWho + "start has " + std::to_string(o.start.size()) + " joints, the limits " +
                                std::to_string(n));
  if (o.moving_joints.empty()) throw std::invalid_argument(kWho + "moving_joints is empty");
  for (std::size_t k = 0; k < o.moving_joints.size(); ++k) {
    const int j = o.moving_joints[k];
    if (j < 0 || j >= n)
      throw std::invalid_argument(kWho + "moving_joints[" + std::to_string(k) + "] = " + std::to_string(j) +
                                  " is not a joint index (0.." + std::to_string(n - 1) + ")");
    if (std::count(o.moving_joints.begin(), o.moving_joints.end(), j) > 1)
      throw std::invalid_argument(kWho + "moving_joints lists joint " + std::to_string(j) + " twice");
    const auto& l = limits[static_cast<std::size_t>(j)];
    if (!(l.velocity > 0) || !(l.acceleration > 0))
      throw std::invalid_argument(kWho + "joint " + std::to_string(j) + " has velocity limit " +
                                  format_number(l.velocity) + " and acceleration limit " +
                                  format_number(l.acceleration) + " (both must be positive)");
    if (!(l.position_max - o.margin > l.position_min + o.margin))
      throw std::invalid_argument(kWho + "margin = " + format_number(o.margin) + " rad leaves no range of joint " +
                                  std::to_string(j) + " [" + format_number(l.position_min) + ", " +
                                  format_number(l.position_max) + "] rad");
  }
  // The default start (zeros) is checked too: a robot whose range excludes 0 needs a start.
  const bool given = o.start.size() == n;
  for (int j = 0; j < n; ++j) {
    const auto& l = limits[static_cast<std::size_t>(j)];
    const double q = given ? o.start[j] : 0.0;
    if (!(q >= l.position_min && q <= l.position_max))
      throw std::invalid_argument(kWho + "start[" + std::to_string(j) + "] = " + format_number(q) + " rad" +
                                  (given ? "" : " (the default)") + " is outside the joint limits [" +
                                  format_number(l.position_min) + ", " + format_number(l.position_max) + "] rad");
  }
}

ViaPointTrajectory build(const std::vector<robot::JointLimits>& limits, const RandomQuinticOptions& o) {
  check_options(limits, o);
  const int n = static_cast<int>(limits.size());
  std::mt19937_64 rng(o.seed);
  const double f = o.speed_fraction;

  std::vector<double> times{0.0};
  std::vector<Vec> points{o.start.size() == n ? o.start : Vec(Vec::Zero(n))};
  double t = 0.0;
  // The guard against floating-point dust: a remainder below 1 us ends the trajectory.
  while (o.duration - t > 1e-6) {
    const Vec& from = points.back();
    Vec to = from;
    double T = o.min_segment;
    for (int j : o.moving_joints) {
      const auto& l = limits[static_cast<std::size_t>(j)];
      const double lo = l.position_min + o.margin, hi = l.position_max - o.margin;
      to[j] = lo + (hi - lo) * unit(rng);
      T = std::max(T, quintic_min_duration(to[j] - from[j], f * l.velocity, f * l.acceleration));
    }
    const double remaining = o.duration - t;
    if (remaining - T < o.min_segment) {
      // Last segment: it must end exactly at the duration. A longer segment only lowers the
      // peaks; a shorter one needs shorter moves: scale every joint's step by lambda so that
      // the peaks over `remaining` are within the limits again (the box is convex, so the
      // scaled set point stays inside it).
      double lambda = 1.0;
      for (int j : o.moving_joints) {
        const auto& l = limits[static_cast<std::size_t>(j)];
        const double d = std::abs(to[j] - from[j]);
        if (d == 0) continue;
        lambda = std::min(lambda, 8.0 * f * l.velocity * remaining / (15.0 * d));
        lambda = std::min(lambda, std::sqrt(3.0) * f * l.acceleration * remaining * remaining / (10.0 * d));
      }
      for (int j : o.moving_joints) to[j] = from[j] + lambda * (to[j] - from[j]);
      T = remaining;
    }
    t = (T == remaining) ? o.duration : t + T;
    times.push_back(t);
    points.push_back(to);
  }
  return ViaPointTrajectory(std::move(times), std::move(points));
}

}  // namespace

RandomQuinticTrajectory::RandomQuinticTrajectory(const std::vector<robot::JointLimits>& limits,
                                                 const RandomQuinticOptions& options)
    : path_(build(limits, options)) {}

std::vector<robot::JointLimits> joint_limits(const robot::RobotDescription& robot) {
  std::vector<robot::JointLimits> out;
  out.reserve(robot.joints.size());
  for (const auto& j : robot.joints) out.push_back(j.limits);
  return out;
}

}  // namespace tauguard::sim
