// Base parameters of the shipped robots: the thesis's count and formulas for the LWR under
// the Table 2.5 zero pattern, determinism, and the known-zero bookkeeping.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tauguard/codegen/dynamics/base_parameters.hpp"
#include "tauguard/codegen/dynamics/closed_form.hpp"
#include "support/robots.hpp"

using namespace tauguard;

namespace {

std::map<std::string, std::string> formulas(const dynamics::BaseParameterSet& b, const robot::RobotDescription& r) {
  const dynamics::ClosedForm cf(b, r);
  std::map<std::string, std::string> out;
  for (std::size_t k = 0; k < cf.size(); ++k) out[b.names[k]] = cf.text(k);
  return out;
}

}  // namespace

TEST(BaseParameters, LwrWithThesisZeroPatternHasTable26) {
  const auto robot = test::shipped_robot("lwr4_zero_pattern");
  const auto b = dynamics::find_base_parameters(robot);
  ASSERT_EQ(b.independent.size(), 25u);
  EXPECT_TRUE(b.closed_form_exact);
  const auto f = formulas(b, robot);
  // Thesis Table 2.6, with l3 = d3 and l5 = d5, theta_1 .. theta_25 in the thesis's words.
  EXPECT_EQ(f.at("MY2R"), "MY2 + MZ3 + d3*(M3 + M4 + M5 + M6 + M7)");           // theta_1
  EXPECT_EQ(f.at("MY3R"), "MY3 + MZ4");                                         // theta_2
  EXPECT_EQ(f.at("MY4R"), "MY4 - MZ5 - d5*(M5 + M6 + M7)");                     // theta_3
  EXPECT_EQ(f.at("MY5R"), "MY5 - MZ6");                                         // theta_4
  EXPECT_EQ(f.at("MY6R"), "MY6 + MZ7");                                         // theta_5
  EXPECT_EQ(f.at("MY7"), "MY7");                                                // theta_6
  EXPECT_EQ(f.at("XX2R"), "XX2 - YY2 + YY3 + 2*d3*MZ3 + d3^2*(M3 + M4 + M5 + M6 + M7)");  // theta_7
  EXPECT_EQ(f.at("XX3R"), "XX3 - YY3 + YY4");                                   // theta_8
  EXPECT_EQ(f.at("XX4R"), "XX4 - YY4 + YY5 + 2*d5*MZ5 + d5^2*(M5 + M6 + M7)");  // theta_9
  EXPECT_EQ(f.at("XX5R"), "XX5 - YY5 + YY6");                                   // theta_10
  EXPECT_EQ(f.at("XX6R"), "XX6 - YY6 + YY7");                                   // theta_11
  EXPECT_EQ(f.at("XX7R"), "XX7 - YY7");                                         // theta_12
  for (int i = 2; i <= 7; ++i) EXPECT_EQ(f.at("YZ" + std::to_string(i)), "YZ" + std::to_string(i));  // 13..18
  EXPECT_EQ(f.at("ZZ1R"), "ZZ1 + YY2");                                         // theta_19
  EXPECT_EQ(f.at("ZZ2R"), "ZZ2 + YY3 + 2*d3*MZ3 + d3^2*(M3 + M4 + M5 + M6 + M7)");  // theta_20
  EXPECT_EQ(f.at("ZZ3R"), "ZZ3 + YY4");                                         // theta_21
  EXPECT_EQ(f.at("ZZ4R"), "ZZ4 + YY5 + 2*d5*MZ5 + d5^2*(M5 + M6 + M7)");        // theta_22
  EXPECT_EQ(f.at("ZZ5R"), "ZZ5 + YY6");                                         // theta_23
  EXPECT_EQ(f.at("ZZ6R"), "ZZ6 + YY7");                                         // theta_24
  EXPECT_EQ(f.at("ZZ7"), "ZZ7");                                                // theta_25
}

TEST(BaseParameters, CountsOfTheShippedRobots) {
  // Without the zero pattern the CAD LWR keeps its small products of inertia and MX terms.
  EXPECT_EQ(dynamics::find_base_parameters(test::shipped_robot("lwr4")).independent.size(), 48u);
  EXPECT_EQ(dynamics::find_base_parameters(test::shipped_robot("puma560")).independent.size(), 40u);
}

TEST(BaseParameters, AreDeterministic) {
  const auto robot = test::shipped_robot("puma560");
  const auto a = dynamics::find_base_parameters(robot);
  const auto b = dynamics::find_base_parameters(robot);
  EXPECT_EQ(a.independent, b.independent);
  EXPECT_EQ(a.names, b.names);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.beta, b.beta);
}

TEST(BaseParameters, SeparateKnownZeroFromUnidentifiable) {
  const auto robot = test::shipped_robot("lwr4_zero_pattern");
  const auto b = dynamics::find_base_parameters(robot);
  // Table 2.5: link 1 keeps ZZ1 only (10 zeros with IA), links 2..7 drop XY, XZ, MX, IA.
  EXPECT_EQ(b.known_zero.size(), 10u + 6u * 4u);
  EXPECT_EQ(b.independent.size() + b.dropped.size() + b.unidentifiable.size() + b.known_zero.size(), 77u);
}

// Right angles rounded as published URDFs and DH tables write them (1.5708 for pi/2 tilts a
// frame by 3.7e-6 rad) leave the base parameters as they are: the same count and the same
// parameters kept and regrouped. The description is perturbed after loading, past the
// import's snapping. With the machine-precision tolerance 1e-7 that the code had instead of
// the description's resolution 1e-4, the PUMA 560 so perturbed had 41 base parameters
// instead of 40, and the weak YZ1 stood for its link's strong columns.
TEST(BaseParameters, RoundedRightAnglesDoNotChangeThem) {
  const auto exact = test::shipped_robot("puma560");
  auto rounded = exact;
  const double rounding = 1.5708 - std::numbers::pi / 2;  // 3.67e-6 rad
  int tilted = 0;
  for (auto& j : rounded.joints) {
    // The twist of a standard-DH link is the rotation about x in its post transform.
    if (std::abs(j.post.R(2, 2)) < 1e-12) {
      j.post.R = j.post.R * Eigen::AngleAxisd(rounding, Eigen::Vector3d::UnitX()).toRotationMatrix();
      ++tilted;
    }
  }
  ASSERT_EQ(tilted, 4);  // alpha = +-pi/2 on joints 1, 3, 4, 5
  const auto a = dynamics::find_base_parameters(exact);
  const auto b = dynamics::find_base_parameters(rounded);
  EXPECT_EQ(a.independent.size(), 40u);
  EXPECT_EQ(b.independent, a.independent);
  EXPECT_EQ(b.dropped, a.dropped);
  EXPECT_EQ(b.unidentifiable.size(), a.unidentifiable.size());
  EXPECT_EQ(b.numeric_rank, a.numeric_rank);
  // The rounding is there and below the tolerance, not at it: link 1's inertia entries that
  // the exact twist leaves without effect have an effect of 7e-6 of YY1's, the dependent
  // columns leave residuals of the same order; the weakest kept column is far above it.
  EXPECT_EQ(a.largest_weak_ratio, 0.0);
  EXPECT_GT(b.largest_weak_ratio, 1e-6);
  EXPECT_LT(b.largest_weak_ratio, 1e-4 / 5);
  EXPECT_LT(b.largest_dropped_residual, 1e-4 / 5);
  EXPECT_GT(b.smallest_kept_residual, 0.1);
  // The failure the tolerance removes: at 1e-7 the rounded robot has more base parameters
  // than its exact geometry.
  dynamics::BaseParameterOptions machine_precision;
  machine_precision.tolerance = 1e-7;
  EXPECT_GT(dynamics::find_base_parameters(rounded, machine_precision).independent.size(), a.independent.size());
}
