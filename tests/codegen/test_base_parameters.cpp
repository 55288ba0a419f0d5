// Base parameters of the shipped robots: the thesis's count and formulas for the LWR under
// the Table 2.5 zero pattern, determinism, and the known-zero bookkeeping.
#include <gtest/gtest.h>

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
