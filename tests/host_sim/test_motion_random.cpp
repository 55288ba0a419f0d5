// Random quintic segments: limits over a dense grid, determinism per seed, held joints.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tauguard/formats/trajectory/limit_check.hpp"
#include "tauguard/formats/trajectory/quintic.hpp"
#include "tauguard/formats/trajectory/random_quintic.hpp"
#include "support/robots.hpp"

namespace tauguard::sim {
namespace {

RandomQuinticOptions lwr_options(std::uint64_t seed) {
  RandomQuinticOptions o;
  o.seed = seed;
  o.duration = 60;
  o.moving_joints = {0, 1, 3};  // the thesis's Chapter 3 case study moves joints 1, 2 and 4
  o.margin = 0.1;
  o.speed_fraction = 0.5;
  return o;
}

TEST(RandomQuintic, StaysWithinTheShrunkLimitsAndTheSpeedFractionOnADenseGrid) {
  const auto robot = test::shipped_robot("lwr4");
  const auto limits = joint_limits(robot);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto o = lwr_options(seed);
    const RandomQuinticTrajectory tr(limits, o);
    EXPECT_DOUBLE_EQ(tr.duration(), o.duration);
    const LimitReport rep = check_limits(tr, limits, 1e-3);
    for (int j : o.moving_joints) {
      const auto& l = limits[static_cast<std::size_t>(j)];
      const auto& u = rep.joints[static_cast<std::size_t>(j)];
      EXPECT_GE(u.q_min, l.position_min + o.margin - 1e-12) << "seed " << seed << " joint " << j;
      EXPECT_LE(u.q_max, l.position_max - o.margin + 1e-12) << "seed " << seed << " joint " << j;
      EXPECT_LE(u.qd_peak, o.speed_fraction * l.velocity * (1 + 1e-9)) << "seed " << seed << " joint " << j;
      EXPECT_LE(u.qdd_peak, o.speed_fraction * l.acceleration * (1 + 1e-9)) << "seed " << seed << " joint " << j;
      // ... and it really moves: a random set point per segment, several segments.
      EXPECT_GT(u.q_max - u.q_min, 0.5) << "seed " << seed << " joint " << j;
    }
    EXPECT_GT(tr.set_points().times().size(), 5u);
    // The held joints never move.
    for (int j : {2, 4, 5, 6}) {
      EXPECT_EQ(rep.joints[static_cast<std::size_t>(j)].q_min, 0);
      EXPECT_EQ(rep.joints[static_cast<std::size_t>(j)].q_max, 0);
    }
  }
}

TEST(RandomQuintic, SegmentDurationsAreSetByTheBindingLimit) {
  // Every segment but the last is either min_segment long or makes some moving joint reach
  // exactly speed_fraction of one of its limits.
  const auto limits = joint_limits(test::shipped_robot("lwr4"));
  const auto o = lwr_options(7);
  const RandomQuinticTrajectory tr(limits, o);
  const auto& t = tr.set_points().times();
  const auto& p = tr.set_points().points();
  for (std::size_t k = 1; k + 1 < t.size(); ++k) {
    const double T = t[k] - t[k - 1];
    double need = o.min_segment;
    for (int j : o.moving_joints) {
      const auto& l = limits[static_cast<std::size_t>(j)];
      need = std::max(need, quintic_min_duration(p[k][j] - p[k - 1][j], o.speed_fraction * l.velocity,
                                                 o.speed_fraction * l.acceleration));
    }
    EXPECT_NEAR(T, need, 1e-9) << "segment " << k;
  }
}

TEST(RandomQuintic, DeterministicPerSeed) {
  const auto limits = joint_limits(test::shipped_robot("lwr4"));
  const RandomQuinticTrajectory a(limits, lwr_options(42)), b(limits, lwr_options(42)), c(limits, lwr_options(43));
  ASSERT_EQ(a.set_points().times(), b.set_points().times());
  for (double t = 0; t < 60; t += 0.37) EXPECT_EQ(a.at(t).q, b.at(t).q) << "t = " << t;
  EXPECT_NE(a.set_points().points()[1], c.set_points().points()[1]);
  EXPECT_GT((a.at(10).q - c.at(10).q).norm(), 1e-3);
}

TEST(RandomQuintic, ShortDurationStillEndsAtRestWithinLimits) {
  const auto limits = joint_limits(test::shipped_robot("puma560"));
  RandomQuinticOptions o;
  o.seed = 5;
  o.duration = 0.3;  // shorter than min_segment: one segment with pulled-in set points
  o.moving_joints = {0, 1, 2};
  o.margin = 0.05;
  o.speed_fraction = 0.8;
  const RandomQuinticTrajectory tr(limits, o);
  EXPECT_DOUBLE_EQ(tr.duration(), 0.3);
  const LimitReport rep = check_limits(tr, limits, 1e-4);
  for (int j : o.moving_joints) {
    const auto& l = limits[static_cast<std::size_t>(j)];
    EXPECT_LE(rep.joints[static_cast<std::size_t>(j)].qd_peak, 0.8 * l.velocity * (1 + 1e-9));
    EXPECT_LE(rep.joints[static_cast<std::size_t>(j)].qdd_peak, 0.8 * l.acceleration * (1 + 1e-9));
  }
  EXPECT_EQ(tr.at(0.3).qd.norm(), 0);
}

TEST(RandomQuintic, OptionErrorsNameTheOptionAndValue) {
  const auto limits = joint_limits(test::shipped_robot("lwr4"));
  auto expect_error = [&](RandomQuinticOptions o, const std::string& fragment) {
    try {
      RandomQuinticTrajectory tr(limits, o);
      ADD_FAILURE() << "no exception; expected '" << fragment << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  auto o = lwr_options(1);
  o.moving_joints = {0, 7};
  expect_error(o, "moving_joints[1] = 7 is not a joint index (0..6)");
  o = lwr_options(1);
  o.margin = 2.2;  // A2's range is +-120 deg = +-2.094 rad
  expect_error(o, "margin = 2.2 rad leaves no range of joint 1");
  o = lwr_options(1);
  o.speed_fraction = 1.5;
  expect_error(o, "speed_fraction = 1.5 must be in (0, 1]");
  o = lwr_options(1);
  o.start = Vec::Zero(7);
  o.start[1] = 3;
  expect_error(o, "start[1] = 3 rad is outside the joint limits");
}

}  // namespace
}  // namespace tauguard::sim
