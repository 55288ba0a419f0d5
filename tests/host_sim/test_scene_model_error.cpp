// The seeded model error between the detector's model and the true plant: every perturbed
// quantity stays within its fraction of the nominal value, the same seed gives the same
// robot and another seed another one, a zero error changes nothing, the perturbed robot is
// still physically consistent, and a fraction outside [0, 1) is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tauguard/formats/robot/description.hpp"
#include "tauguard/host_sim/scene/model_error.hpp"
#include "support/robots.hpp"

using namespace tauguard;

namespace {

// |perturbed / nominal - 1| <= e (0/0 counts as within).
void expect_within(double perturbed, double nominal, double e, const std::string& what) {
  if (nominal == 0) {
    EXPECT_EQ(perturbed, 0) << what;
    return;
  }
  EXPECT_LE(std::abs(perturbed / nominal - 1), e + 1e-12) << what;
}

// The largest relative change of any link mass in `b` against `a`.
double largest_mass_change(const robot::RobotDescription& a, const robot::RobotDescription& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.links.size(); ++i) {
    if (a.links[i].mass > 0) worst = std::max(worst, std::abs(b.links[i].mass / a.links[i].mass - 1));
  }
  return worst;
}

}  // namespace

TEST(ModelError, EveryFactorStaysWithinItsFraction) {
  const auto nominal = test::shipped_robot("puma560");
  const auto r = sim::with_model_error(nominal, 0.15, 0.10, 7);
  for (std::size_t i = 0; i < nominal.links.size(); ++i) {
    const auto& n = nominal.links[i];
    const auto& p = r.links[i];
    const std::string link = "link " + std::to_string(i + 1);
    expect_within(p.mass, n.mass, 0.15, link + " mass");
    expect_within(p.rotor_inertia, n.rotor_inertia, 0.15, link + " rotor inertia");
    expect_within(p.com.norm(), n.com.norm(), 0.15, link + " com");
    expect_within(p.inertia_com.trace(), n.inertia_com.trace(), 0.15, link + " inertia");
    // Scaled, not rotated: the COM keeps its direction.
    if (n.com.norm() > 0) {
      EXPECT_NEAR(p.com.normalized().dot(n.com.normalized()), 1.0, 1e-12) << link;
    }
  }
  for (std::size_t j = 0; j < nominal.joints.size(); ++j) {
    const auto& n = nominal.joints[j].friction;
    const auto& p = r.joints[j].friction;
    const std::string joint = "joint " + std::to_string(j + 1);
    expect_within(p.coulomb_pos, n.coulomb_pos, 0.10, joint + " C+");
    expect_within(p.coulomb_neg, n.coulomb_neg, 0.10, joint + " C-");
    expect_within(p.viscous, n.viscous, 0.10, joint + " viscous");
    ASSERT_EQ(p.lugre.has_value(), n.lugre.has_value()) << joint;
    if (n.lugre) {
      expect_within(p.lugre->sigma0, n.lugre->sigma0, 0.10, joint + " sigma0");
      expect_within(p.lugre->coulomb, n.lugre->coulomb, 0.10, joint + " F_c");
      EXPECT_GE(p.lugre->stiction, p.lugre->coulomb) << joint;  // LuGre needs F_s >= F_c
    }
  }
  // The error is really there: some link mass moved by more than 1 %.
  EXPECT_GT(largest_mass_change(nominal, r), 0.01);
  EXPECT_NO_THROW(robot::validate(r));  // still physically consistent
}

TEST(ModelError, SameSeedSameRobotOtherSeedOtherRobot) {
  const auto nominal = test::shipped_robot("lwr4");
  const auto a = sim::with_model_error(nominal, 0.05, 0.05, 4);
  const auto b = sim::with_model_error(nominal, 0.05, 0.05, 4);
  const auto c = sim::with_model_error(nominal, 0.05, 0.05, 5);
  EXPECT_EQ(largest_mass_change(a, b), 0.0);
  EXPECT_GT(largest_mass_change(a, c), 1e-4);
}

TEST(ModelError, ZeroErrorLeavesTheRobotAsItIs) {
  const auto nominal = test::shipped_robot("puma560_shaft");
  const auto r = sim::with_model_error(nominal, 0, 0, 11);
  for (std::size_t i = 0; i < nominal.links.size(); ++i) {
    EXPECT_EQ(r.links[i].classical(), nominal.links[i].classical()) << "link " << i + 1;
    EXPECT_EQ(r.joints[i].friction.coulomb_pos, nominal.joints[i].friction.coulomb_pos);
  }
}

TEST(ModelError, FractionsOutsideZeroToOneAreRefused) {
  const auto nominal = test::shipped_robot("lwr4");
  EXPECT_THROW(sim::with_model_error(nominal, -0.1, 0, 1), std::invalid_argument);
  EXPECT_THROW(sim::with_model_error(nominal, 1.0, 0, 1), std::invalid_argument);
  EXPECT_THROW(sim::with_model_error(nominal, 0, 1.5, 1), std::invalid_argument);
}

// A sigmoid's three parameters are scaled like the other friction levels, and differently
// for each joint; the law stays one (phi1 >= 0, phi2 > 0).
TEST(ModelError, SigmoidParametersAreScaledWithinTheFraction) {
  const auto nominal = test::shipped_robot("panda");
  const auto r = sim::with_model_error(nominal, 0.05, 0.10, 3);
  double moved = 0;
  for (std::size_t j = 0; j < nominal.joints.size(); ++j) {
    const auto& n = *nominal.joints[j].friction.sigmoid;
    ASSERT_TRUE(r.joints[j].friction.sigmoid.has_value()) << j;
    const auto& p = *r.joints[j].friction.sigmoid;
    const std::string joint = "joint " + std::to_string(j + 1);
    expect_within(p.phi1, n.phi1, 0.10, joint + " phi1");
    expect_within(p.phi2, n.phi2, 0.10, joint + " phi2");
    expect_within(p.phi3, n.phi3, 0.10, joint + " phi3");
    moved = std::max(moved, std::abs(p.phi1 / n.phi1 - 1));
  }
  EXPECT_GT(moved, 0.01);
  EXPECT_NO_THROW(robot::validate(r));
}
