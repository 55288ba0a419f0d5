// Constant-velocity sweeps: plateaus at exactly the commanded speeds, smooth blends, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tauguard/formats/trajectory/sweep.hpp"

namespace tauguard::sim {
namespace {

SweepOptions options() {
  SweepOptions o;
  o.joint = 1;
  o.hold = Vec::Zero(3);
  o.hold[0] = 0.4;
  o.hold[2] = -0.2;
  o.from = -1.0;
  o.to = 1.5;
  o.speeds = {0.5, 1.0, 2.0};
  o.acceleration = 8.0;
  o.dwell = 0.25;
  return o;
}

TEST(Sweep, PlateausHoldTheCommandedVelocities) {
  const SweepTrajectory tr(options());
  ASSERT_EQ(tr.plateaus().size(), 6u);  // up and down per speed
  const double expected[] = {0.5, -0.5, 1.0, -1.0, 2.0, -2.0};
  for (std::size_t k = 0; k < 6; ++k) {
    const Plateau& p = tr.plateaus()[k];
    EXPECT_DOUBLE_EQ(p.velocity, expected[k]);
    EXPECT_GT(p.t_end, p.t_begin);
    for (int i = 0; i <= 20; ++i) {
      const double t = p.t_begin + (p.t_end - p.t_begin) * i / 20.0;
      const Reference r = tr.at(t);
      EXPECT_NEAR(r.qd[1], expected[k], 1e-12) << "plateau " << k << " t = " << t;
      EXPECT_NEAR(r.qdd[1], 0, 1e-9) << "plateau " << k << " t = " << t;
    }
  }
  // The thesis's sweep speeds: magnitudes of -2, -1.84, ..., 2 rad/s.
  const auto s = sweep_speeds(0.08, 0.16, 2.0);
  ASSERT_EQ(s.size(), 13u);
  EXPECT_DOUBLE_EQ(s.front(), 0.08);
  EXPECT_NEAR(s.back(), 2.0, 1e-12);
}

TEST(Sweep, StaysBetweenTheEndsAndHoldsTheOtherJoints) {
  const SweepOptions o = options();
  const SweepTrajectory tr(o);
  double qmin = 1e9, qmax = -1e9, amax = 0;
  for (double t = 0; t <= tr.duration(); t += 1e-4) {
    const Reference r = tr.at(t);
    qmin = std::min(qmin, r.q[1]);
    qmax = std::max(qmax, r.q[1]);
    amax = std::max(amax, std::abs(r.qdd[1]));
    ASSERT_EQ(r.q[0], 0.4);
    ASSERT_EQ(r.q[2], -0.2);
  }
  EXPECT_NEAR(qmin, o.from, 1e-12);
  EXPECT_NEAR(qmax, o.to, 1e-9);
  EXPECT_NEAR(amax, o.acceleration, 1e-3);  // the blend's peak is the given acceleration
  EXPECT_NEAR(tr.at(tr.duration() + 1).q[1], o.from, 1e-12);
  EXPECT_EQ(tr.at(tr.duration() + 1).qd[1], 0);
}

TEST(Sweep, DerivativesAreTheNumericalDerivatives) {
  const SweepTrajectory tr(options());
  const double h = 1e-6;
  for (double t = 0.003; t < tr.duration(); t += 0.0127) {
    const Reference m = tr.at(t - h), c = tr.at(t), p = tr.at(t + h);
    EXPECT_NEAR((p.q[1] - m.q[1]) / (2 * h), c.qd[1], 1e-6) << "t = " << t;
    EXPECT_NEAR((p.qd[1] - m.qd[1]) / (2 * h), c.qdd[1], 1e-4) << "t = " << t;
  }
}

TEST(Sweep, RejectsASpeedThatTheRangeCannotHold) {
  SweepOptions o = options();
  o.speeds = {0.5, 6.0};
  try {
    SweepTrajectory tr(o);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("speeds[1] = 6 rad/s needs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("more than |to - from| = 2.5 rad"), std::string::npos) << e.what();
  }
  o = options();
  o.joint = 3;
  EXPECT_THROW(SweepTrajectory{o}, std::invalid_argument);
}

}  // namespace
}  // namespace tauguard::sim
