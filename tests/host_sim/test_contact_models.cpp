// ISO/TS 15066 body regions, the spring-damper obstacle and the scheduled force profiles.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tauguard/host_sim/contact/body_regions.hpp"
#include "tauguard/host_sim/contact/force_profile.hpp"
#include "tauguard/host_sim/contact/obstacle.hpp"

namespace tauguard::sim {
namespace {

const Eigen::Vector3d kZero = Eigen::Vector3d::Zero();

TEST(BodyRegions, Iso15066TableA3Values) {
  ASSERT_EQ(body_regions().size(), 12u);
  EXPECT_EQ(body_region("skull").stiffness_n_per_mm, 150);
  EXPECT_EQ(body_region("skull").effective_mass_kg, 4.4);
  EXPECT_EQ(body_region("chest").stiffness_n_per_mm, 25);
  EXPECT_EQ(body_region("chest").effective_mass_kg, 40);
  EXPECT_EQ(body_region("chest").stiffness_n_per_m(), 25000);
  EXPECT_EQ(body_region("abdomen").stiffness_n_per_mm, 10);
  EXPECT_EQ(body_region("upper_arm").stiffness_n_per_mm, 30);
  EXPECT_EQ(body_region("upper_arm").effective_mass_kg, 3);
  EXPECT_EQ(body_region("lower_arm").stiffness_n_per_mm, 40);
  EXPECT_EQ(body_region("lower_arm").effective_mass_kg, 2);
  EXPECT_EQ(body_region("hand").effective_mass_kg, 0.6);
  EXPECT_EQ(body_region("lower_leg").stiffness_n_per_mm, 60);
  EXPECT_EQ(body_region("lower_leg").effective_mass_kg, 75);
  for (const BodyRegion& r : body_regions()) EXPECT_EQ(&body_region(r.name), &r);
}

TEST(BodyRegions, UnknownNameListsTheValidOnes) {
  try {
    body_region("elbow");
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown body region 'elbow'"), std::string::npos) << m;
    EXPECT_NE(m.find("skull, face, neck, back, chest, abdomen, pelvis, upper_arm, lower_arm, hand, thigh, lower_leg"),
              std::string::npos)
        << m;
  }
}

PlaneObstacle chest_wall(double zeta = 0.5, double t_start = -INFINITY, double t_end = INFINITY) {
  // A chest 0.6 m in front of the base, facing the robot (normal -x).
  return PlaneObstacle("chest", {6, Eigen::Vector3d(0, 0, 0.1)},
                       body_region_plane(body_region("chest"), Eigen::Vector3d(0.6, 0, 0), Eigen::Vector3d(-2, 0, 0),
                                         zeta, t_start, t_end));
}

TEST(PlaneObstacle, SpringForceAtRestIsKTimesPenetrationAlongTheNormal) {
  const PlaneObstacle wall = chest_wall();
  EXPECT_EQ(wall.spec().normal, Eigen::Vector3d(-1, 0, 0));  // normalised
  const Eigen::Vector3d p(0.605, 0.2, 1.0);                   // 5 mm in
  EXPECT_NEAR(wall.penetration(p), 0.005, 1e-15);
  const Eigen::Vector3d f = wall.force(0, p, kZero);
  EXPECT_NEAR(f.x(), -25000 * 0.005, 1e-9);  // 125 N pushing the robot back out
  EXPECT_EQ(f.y(), 0);
  EXPECT_EQ(f.z(), 0);
  EXPECT_TRUE(wall.in_contact(f));
}

TEST(PlaneObstacle, ZeroWhenNotPenetratingOrNotPresent) {
  const PlaneObstacle wall = chest_wall();
  EXPECT_EQ(wall.force(0, Eigen::Vector3d(0.599, 0, 0), Eigen::Vector3d(5, 0, 0)), kZero);  // approaching, outside
  EXPECT_EQ(wall.force(0, Eigen::Vector3d(0.6, 0, 0), Eigen::Vector3d(5, 0, 0)), kZero);    // on the surface
  EXPECT_FALSE(wall.in_contact(wall.force(0, Eigen::Vector3d(0.5, 0, 0), kZero)));
  const PlaneObstacle strike = chest_wall(0.5, 2.0, 2.5);
  const Eigen::Vector3d inside(0.61, 0, 0);
  EXPECT_EQ(strike.force(1.999, inside, kZero), kZero);
  EXPECT_GT(strike.force(2.0, inside, kZero).norm(), 0);
  EXPECT_GT(strike.force(2.499, inside, kZero).norm(), 0);
  EXPECT_EQ(strike.force(2.5, inside, kZero), kZero);
}

TEST(PlaneObstacle, DampingFromTheRegionsMassAndNeverPulls) {
  const PlaneObstacle wall = chest_wall(0.5);
  const double D = 2 * 0.5 * std::sqrt(25000.0 * 40.0);
  EXPECT_NEAR(wall.spec().damping, D, 1e-9);
  const Eigen::Vector3d p(0.602, 0, 0);  // 2 mm in
  // Moving in at 0.1 m/s: K d + D d'.
  EXPECT_NEAR(wall.force(0, p, Eigen::Vector3d(0.1, 0, 0)).x(), -(25000 * 0.002 + D * 0.1), 1e-9);
  // Pulling out at 0.1 m/s: K d - D 0.1 < 0 -> zero, never a pull toward the obstacle.
  ASSERT_LT(25000 * 0.002 - D * 0.1, 0);
  EXPECT_EQ(wall.force(0, p, Eigen::Vector3d(-0.1, 0, 0)), kZero);
  // Tangential velocity changes nothing.
  EXPECT_NEAR(wall.force(0, p, Eigen::Vector3d(0, 3, -2)).x(), -50, 1e-9);
  // Everywhere: the force is along +n or zero.
  for (double x = 0.55; x < 0.65; x += 0.001)
    for (double v = -1; v <= 1; v += 0.05) EXPECT_LE(wall.force(0, Eigen::Vector3d(x, 0, 0), Eigen::Vector3d(v, 0, 0)).x(), 0);
}

TEST(PlaneObstacle, ErrorsNameTheField) {
  PlaneObstacleSpec s;
  s.normal = kZero;
  s.stiffness = 1;
  EXPECT_THROW(PlaneObstacle("x", {}, s), std::invalid_argument);
  s.normal = Eigen::Vector3d::UnitZ();
  s.stiffness = -3;
  try {
    PlaneObstacle("wall", {}, s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("PlaneObstacle 'wall': stiffness = -3 N/m must be positive"), std::string::npos)
        << e.what();
  }
}

TEST(ForceProfile, ImpulseIsAHalfSineOfThePeakAndDuration) {
  const auto f = ForceProfile::impulse("hit", {2, kZero}, Eigen::Vector3d(0, 0, -3), 80, 0.05, 1.0);
  EXPECT_EQ(f.direction(), Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(f.magnitude(0.999), 0);
  EXPECT_EQ(f.magnitude(1.0), 0);
  EXPECT_NEAR(f.magnitude(1.025), 80, 1e-9);
  EXPECT_NEAR(f.magnitude(1.0125), 80 * std::sin(M_PI / 4), 1e-9);
  EXPECT_EQ(f.magnitude(1.05), 0);
  EXPECT_DOUBLE_EQ(f.t_end(), 1.05);
  EXPECT_NEAR(f.force(1.025, kZero, kZero).z(), -80, 1e-9);
  double peak = 0;
  for (double t = 0.9; t < 1.2; t += 1e-5) peak = std::max(peak, f.magnitude(t));
  EXPECT_NEAR(peak, 80, 1e-6);
}

TEST(ForceProfile, RampRisesHoldsAndFalls) {
  const auto f = ForceProfile::ramp("push", {3, kZero}, Eigen::Vector3d(1, 0, 0), 40, 0.2, 0.5, 0.1, 2.0);
  EXPECT_NEAR(f.magnitude(2.1), 20, 1e-9);
  EXPECT_NEAR(f.magnitude(2.2), 40, 1e-9);
  EXPECT_NEAR(f.magnitude(2.6), 40, 1e-9);
  EXPECT_NEAR(f.magnitude(2.75), 20, 1e-9);
  EXPECT_NEAR(f.magnitude(2.8), 0, 1e-9);
  EXPECT_EQ(f.magnitude(2.8001), 0);
  EXPECT_DOUBLE_EQ(f.t_end(), 2.8);
}

TEST(ForceProfile, ClampHoldsThePeakUntilRelease) {
  const auto f = ForceProfile::clamp("pinch", {4, kZero}, Eigen::Vector3d(0, 1, 0), 150, 0.3, 1.0, 4.0);
  EXPECT_NEAR(f.magnitude(1.15), 75, 1e-9);
  EXPECT_NEAR(f.magnitude(1.3), 150, 1e-9);
  EXPECT_NEAR(f.magnitude(3.999), 150, 1e-9);
  EXPECT_EQ(f.magnitude(4.0), 0);
  EXPECT_THROW(ForceProfile::clamp("pinch", {}, Eigen::Vector3d(0, 1, 0), 150, 0.3, 1.0, 1.2), std::invalid_argument);
  try {
    ForceProfile::impulse("hit", {}, kZero, 80, 0.05, 1.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ForceProfile 'hit': |direction| = 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tauguard::sim
