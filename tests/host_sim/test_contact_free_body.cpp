// The free body part: a strike by a prescribed (infinitely heavy) robot point on a free mass
// behind an undamped spring has the closed forms of the elastic two-body contact.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tauguard/host_sim/contact/body_regions.hpp"
#include "tauguard/host_sim/contact/free_body.hpp"
#include "tauguard/host_sim/contact/recorder.hpp"

namespace tauguard::sim {
namespace {

TEST(FreeBodyContact, ElasticStrikeMatchesTheTwoBodyClosedForms) {
  const BodyRegion& arm = body_region("lower_arm");  // 40 N/mm, 2 kg
  const double K = arm.stiffness_n_per_m(), m = arm.effective_mass_kg, v0 = 0.5, cycle = 1e-3;
  FreeBodyContact body("forearm", {3, Eigen::Vector3d::Zero()},
                       body_region_plane(arm, Eigen::Vector3d(0.6, 0, 0), Eigen::Vector3d(-1, 0, 0), 0.0), m);
  ContactRecorder rec(1);
  const Eigen::Vector3d v(v0, 0, 0);
  for (long k = 0; k <= 300; ++k) {
    const double t = static_cast<double>(k) * cycle;
    const Eigen::Vector3d p(0.55 + v0 * t, 0, 0);  // reaches the surface at t = 0.1 s
    body.advance(t, p, v);
    const Eigen::Vector3d f = body.force(t, p, v);
    EXPECT_LE(f.x(), 0);  // pushes the robot back, never pulls
    rec.record(0, t, f.norm());
  }
  const auto events = rec.events();
  ASSERT_EQ(events.size(), 1u);
  const double duration = std::numbers::pi * std::sqrt(m / K);
  EXPECT_NEAR(events[0].t_start, 0.1, cycle + 1e-9);
  EXPECT_NEAR(events[0].t_end - events[0].t_start, duration, 2 * cycle);
  EXPECT_NEAR(events[0].peak, v0 * std::sqrt(K * m), 0.002 * v0 * std::sqrt(K * m));
  EXPECT_NEAR(body.velocity(), 2 * v0, 0.002 * v0);  // the body leaves at twice the striker's speed
}

TEST(FreeBodyContact, ForceDoesNotChangeStateAndRejectsABadMass) {
  const BodyRegion& hand = body_region("hand");
  FreeBodyContact body("hand", {}, body_region_plane(hand, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.2),
                       hand.effective_mass_kg);
  const Eigen::Vector3d inside(0, 0, -0.001), still = Eigen::Vector3d::Zero();
  const Eigen::Vector3d f1 = body.force(0, inside, still), f2 = body.force(0, inside, still);
  EXPECT_EQ(f1, f2);
  EXPECT_NEAR(f1.z(), 75000 * 0.001, 1e-9);
  EXPECT_EQ(body.displacement(), 0);
  EXPECT_THROW(FreeBodyContact("x", {}, body_region_plane(hand, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.2), 0),
               std::invalid_argument);
}

}  // namespace
}  // namespace tauguard::sim
