// The rest-to-rest quintic and the via-point trajectory built from it.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tauguard/formats/trajectory/quintic.hpp"
#include "tauguard/formats/trajectory/via_points.hpp"

namespace tauguard::sim {
namespace {

Vec vec(std::initializer_list<double> v) {
  Vec out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

TEST(Quintic, BlendIsRestToRestFromZeroToOne) {
  const Blend b0 = quintic_blend(0), b1 = quintic_blend(1);
  EXPECT_EQ(b0.s, 0);
  EXPECT_EQ(b0.ds, 0);
  EXPECT_EQ(b0.dds, 0);
  EXPECT_DOUBLE_EQ(b1.s, 1);
  EXPECT_NEAR(b1.ds, 0, 1e-12);
  EXPECT_NEAR(b1.dds, 0, 1e-12);
  EXPECT_DOUBLE_EQ(quintic_blend(0.5).s, 0.5);
  EXPECT_DOUBLE_EQ(quintic_blend_integral(1), 0.5);
}

TEST(Quintic, PeaksMatchTheClosedForms) {
  const double q0 = -0.3, q1 = 1.2, T = 2.0;
  double vmax = 0, amax = 0;
  for (int k = 0; k <= 200000; ++k) {
    const ScalarMotion m = rest_to_rest_quintic(q0, q1, T, T * k / 200000.0);
    vmax = std::max(vmax, std::abs(m.qd));
    amax = std::max(amax, std::abs(m.qdd));
  }
  EXPECT_NEAR(vmax, quintic_peak_velocity(q1 - q0, T), 1e-9);
  EXPECT_NEAR(amax, quintic_peak_acceleration(q1 - q0, T), 1e-6);
  EXPECT_DOUBLE_EQ(quintic_peak_velocity(1.5, 2.0), 15.0 * 1.5 / 16.0);
  EXPECT_DOUBLE_EQ(quintic_peak_acceleration(1.5, 2.0), 10.0 * 1.5 / (std::sqrt(3.0) * 4.0));
}

TEST(Quintic, MinDurationMeetsTheBindingLimitExactly) {
  // Velocity-bound: a long move at a generous acceleration.
  double T = quintic_min_duration(3.0, 1.0, 100.0);
  EXPECT_DOUBLE_EQ(quintic_peak_velocity(3.0, T), 1.0);
  EXPECT_LT(quintic_peak_acceleration(3.0, T), 100.0);
  // Acceleration-bound.
  T = quintic_min_duration(3.0, 100.0, 1.0);
  EXPECT_NEAR(quintic_peak_acceleration(3.0, T), 1.0, 1e-12);
  EXPECT_LT(quintic_peak_velocity(3.0, T), 100.0);
}

ViaPointTrajectory table_like() {
  return ViaPointTrajectory({0, 1.25, 2.5, 3.75, 5},
                            {vec({0, -1.5}), vec({0, -1.5}), vec({0.8, -1.5}), vec({0, -0.7}), vec({0, -1.5})});
}

TEST(ViaPoints, PassThroughEveryPointAtRest) {
  const ViaPointTrajectory tr = table_like();
  EXPECT_EQ(tr.dof(), 2);
  EXPECT_DOUBLE_EQ(tr.duration(), 5);
  for (std::size_t k = 0; k < tr.times().size(); ++k) {
    const Reference r = tr.at(tr.times()[k]);
    EXPECT_TRUE(r.q.isApprox(tr.points()[k])) << "via point " << k;
    EXPECT_EQ(r.qd.norm(), 0) << "via point " << k;
    EXPECT_EQ(r.qdd.norm(), 0) << "via point " << k;
  }
}

TEST(ViaPoints, ContinuousInPositionVelocityAccelerationAcrossPoints) {
  const ViaPointTrajectory tr = table_like();
  const double h = 1e-7;
  for (std::size_t k = 1; k + 1 < tr.times().size(); ++k) {
    const double t = tr.times()[k];
    const Reference before = tr.at(t - h), after = tr.at(t + h);
    EXPECT_LT((before.q - after.q).norm(), 1e-9) << "at " << t;
    EXPECT_LT((before.qd - after.qd).norm(), 1e-6) << "at " << t;
    // qdd goes through zero at a via point with a finite jerk: the one-sided values differ by O(h).
    EXPECT_LT((before.qdd - after.qdd).norm(), 1e-4) << "at " << t;
  }
}

TEST(ViaPoints, DerivativesAreTheNumericalDerivatives) {
  const ViaPointTrajectory tr = table_like();
  const double h = 1e-5;
  for (double t = 0.01; t < 5; t += 0.0731) {
    const Reference m = tr.at(t - h), c = tr.at(t), p = tr.at(t + h);
    EXPECT_LT(((p.q - m.q) / (2 * h) - c.qd).norm(), 1e-6) << "t = " << t;
    EXPECT_LT(((p.qd - m.qd) / (2 * h) - c.qdd).norm(), 1e-5) << "t = " << t;
  }
}

TEST(ViaPoints, HoldsTheEndsOutsideTheTimes) {
  const ViaPointTrajectory tr = table_like();
  EXPECT_TRUE(tr.at(-1).q.isApprox(tr.points().front()));
  const Reference late = tr.at(100);
  EXPECT_TRUE(late.q.isApprox(tr.points().back()));
  EXPECT_EQ(late.qd.norm(), 0);
  EXPECT_EQ(late.qdd.norm(), 0);
}

void expect_error(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one containing '" << fragment << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(ViaPoints, ConstructorNamesWhatIsWrong) {
  expect_error([] { ViaPointTrajectory({}, {}); }, "no via points");
  expect_error([] { ViaPointTrajectory({0, 1}, {vec({0})}); }, "2 times but 1 points");
  expect_error([] { ViaPointTrajectory({0, 2.5, 2.5}, {vec({0}), vec({1}), vec({2})}); },
               "times[2] = 2.5 is not after times[1] = 2.5");
  expect_error([] { ViaPointTrajectory({-1, 2}, {vec({0}), vec({1})}); }, "times[0] = -1 is negative");
  expect_error([] { ViaPointTrajectory({0, 1}, {vec({0, 1}), vec({1})}); }, "points[1] has 1 joints, points[0] has 2");
  expect_error([] { ViaPointTrajectory({0, 1}, {vec({0}), vec({NAN})}); }, "points[1][0] is not finite");
}

}  // namespace
}  // namespace tauguard::sim
