#include "tauguard/formats/trajectory/via_points.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tauguard/formats/trajectory/quintic.hpp"
#include "tauguard/formats/common/text.hpp"

namespace tauguard::sim {

ViaPointTrajectory::ViaPointTrajectory(std::vector<double> times, std::vector<Vec> points)
    : times_(std::move(times)), points_(std::move(points)) {
  const std::string who = "ViaPointTrajectory: ";
  if (times_.empty()) throw std::invalid_argument(who + "no via points (times is empty)");
  if (times_.size() != points_.size())
    throw std::invalid_argument(who + std::to_string(times_.size()) + " times but " +
                                std::to_string(points_.size()) + " points (one point per time)");
  const auto n = points_.front().size();
  if (n < 1 || n > kMaxDof)
    throw std::invalid_argument(who + "points[0] has " + std::to_string(n) + " joints (1.." +
                                std::to_string(kMaxDof) + " allowed)");
  for (std::size_t k = 0; k < times_.size(); ++k) {
    const std::string at = "[" + std::to_string(k) + "]";
    if (!std::isfinite(times_[k])) throw std::invalid_argument(who + "times" + at + " is not finite");
    if (k == 0 && times_[0] < 0)
      throw std::invalid_argument(who + "times[0] = " + format_number(times_[0]) + " is negative");
    if (k > 0 && !(times_[k] > times_[k - 1]))
      throw std::invalid_argument(who + "times" + at + " = " + format_number(times_[k]) + " is not after times[" +
                                  std::to_string(k - 1) + "] = " + format_number(times_[k - 1]) +
                                  " (times must increase strictly)");
    if (points_[k].size() != n)
      throw std::invalid_argument(who + "points" + at + " has " + std::to_string(points_[k].size()) +
                                  " joints, points[0] has " + std::to_string(n));
    for (Eigen::Index j = 0; j < n; ++j)
      if (!std::isfinite(points_[k][j]))
        throw std::invalid_argument(who + "points" + at + "[" + std::to_string(j) + "] is not finite");
  }
}

Reference ViaPointTrajectory::at(double t) const {
  const auto n = points_.front().size();
  Reference r{Vec::Zero(n), Vec::Zero(n), Vec::Zero(n)};
  if (!(t > times_.front())) {  // also NaN: hold the start rather than read out of range
    r.q = points_.front();
    return r;
  }
  if (t >= times_.back()) {
    r.q = points_.back();
    return r;
  }
  // The segment [times_[k-1], times_[k]) containing t; k >= 1 because t > times_[0].
  const auto k = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
  const double t0 = times_[k - 1], T = times_[k] - t0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const ScalarMotion m = rest_to_rest_quintic(points_[k - 1][j], points_[k][j], T, t - t0);
    r.q[j] = m.q;
    r.qd[j] = m.qd;
    r.qdd[j] = m.qdd;
  }
  return r;
}

}  // namespace tauguard::sim
