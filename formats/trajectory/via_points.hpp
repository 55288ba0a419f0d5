// A trajectory through time-stamped via points, at rest at every via point, with a
// rest-to-rest quintic per joint between consecutive points: the construction of the
// thesis's Tables 5.1 (PUMA 560) and 5.8 (LWR). Being at rest at each point makes q, qd and
// qdd continuous across points. Before the first time it holds the first point, after the
// last time the last point.
#pragma once

#include <vector>

#include "tauguard/formats/trajectory/trajectory.hpp"

namespace tauguard::sim {

class ViaPointTrajectory final : public Trajectory {
 public:
  // times: at least one, finite, strictly increasing, times[0] >= 0 (s). points: one per
  // time, all of the same size 1..kMaxDof, finite (rad). Throws std::invalid_argument
  // naming the offending index and value.
  ViaPointTrajectory(std::vector<double> times, std::vector<Vec> points);

  Reference at(double t) const override;
  double duration() const override { return times_.back(); }
  int dof() const override { return static_cast<int>(points_.front().size()); }

  const std::vector<double>& times() const { return times_; }
  const std::vector<Vec>& points() const { return points_; }

 private:
  std::vector<double> times_;
  std::vector<Vec> points_;
};

}  // namespace tauguard::sim
