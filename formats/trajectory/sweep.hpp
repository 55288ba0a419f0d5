// Constant-velocity sweeps of one joint, the friction-identification motion of the
// thesis's Section 2.4.1 (each joint moved alone at constant velocities from -2 to 2 rad/s
// in steps of 0.16 rad/s; the other joints held). For every speed v the joint goes from
// `from` to `to` at +v (sign of to - from) and back at -v. Each pass blends the velocity
// from 0 to v with the quintic blend s (so the acceleration is smooth and starts and ends
// at zero), cruises at exactly v, and blends back to 0; between passes it rests for `dwell`.
// The blend time is 15 v / (8 a) so that the peak acceleration is exactly a.
#pragma once

#include <vector>

#include "tauguard/formats/trajectory/trajectory.hpp"

namespace tauguard::sim {

struct SweepOptions {
  int joint = 0;               // 0-based index of the swept joint
  Vec hold;                    // rad, every joint; the swept joint's entry is ignored (it starts at `from`)
  double from = 0, to = 0;     // rad, the two ends of every pass, from != to
  std::vector<double> speeds;  // rad/s, magnitudes > 0, in the order they are run
  double acceleration = 0;     // rad/s^2, peak of the blends, > 0
  double dwell = 0;            // s, rest at each end of a pass, >= 0
};

// A window of constant velocity (the cruise of one pass).
struct Plateau {
  double t_begin, t_end;  // s
  double velocity;        // rad/s, signed
};

class SweepTrajectory final : public Trajectory {
 public:
  // Throws std::invalid_argument naming the option and value that is wrong, e.g. a speed
  // too high to reach and leave within |to - from| at the given acceleration.
  explicit SweepTrajectory(const SweepOptions& options);

  Reference at(double t) const override;
  double duration() const override { return duration_; }
  int dof() const override { return static_cast<int>(hold_.size()); }

  const std::vector<Plateau>& plateaus() const { return plateaus_; }

 private:
  struct Pass {
    double t0;        // start of the velocity blend
    double q0;        // position at t0
    double v;         // signed cruise velocity
    double t_blend;   // duration of each velocity blend
    double t_cruise;  // duration of the cruise
  };
  int joint_;
  Vec hold_;
  std::vector<Pass> passes_;
  std::vector<Plateau> plateaus_;
  double duration_ = 0;
};

// first, first + step, ... up to last (inclusive within step/1000): the thesis's speeds are
// sweep_speeds(0.08, 0.16, 2.0), the magnitudes of -2, -1.84, ..., 2 rad/s.
std::vector<double> sweep_speeds(double first, double step, double last);

}  // namespace tauguard::sim
