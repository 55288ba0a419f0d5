// The shared file formats read and written in one place (formats/): a shipped file read and
// written again is the same file, byte for byte, and what a writer writes its reader reads
// back to the same values.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "tauguard/formats/robot/identified_parameters.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/formats/trajectory/fourier.hpp"
#include "tauguard/formats/trajectory/random_quintic.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"

namespace tauguard {
namespace {

const std::string kRoot = TAUGUARD_SOURCE_DIR;

std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(FormatsFiles, ShippedIdentifiedParametersAreWhatTheWriterWrites) {
  const std::string path = kRoot + "/robots/identified/lwr4_identified.yaml";
  const robot::IdentifiedParameters p = robot::load_identified_parameters(path);
  ASSERT_GT(p.base.size(), 10u);
  EXPECT_EQ(p.fit.method, "relative_weight_elimination");
  EXPECT_GT(p.fit.equations, 0);
  EXPECT_FALSE(p.sources.empty());
  EXPECT_EQ(robot::identified_parameters_yaml(p), read(path));
}

TEST(FormatsFiles, IdentifiedParametersRoundTrip) {
  robot::IdentifiedParameters p;
  p.robot = "arm";
  p.sources = {"a.csv", "b \"quoted\".csv"};
  p.torque = "commanded";
  p.fit = {"least_squares", 1234, 1, 145, 0.5, 0.125, 0.99, 1e3, 3};
  p.base = {{"ZZ1R", 1.0 / 3, 1e-4, 3e-4, true}, {"MX2", -2.5e-7, 1e-6, 3e-6, false}};
  p.friction.resize(2);
  p.friction[1].viscous = robot::IdentifiedParameter{"", 0.7, 0.01, 0.03, true};
  p.elasticity = {{"", 1e-3, 1e-4, 3e-4, true}, {"", 2e-3, 1e-4, 3e-4, true}};
  const robot::IdentifiedParameters r =
      robot::load_identified_parameters_string(robot::identified_parameters_yaml(p), "round-trip.yaml");
  EXPECT_EQ(r.robot, p.robot);
  EXPECT_EQ(r.sources, p.sources);
  EXPECT_EQ(r.torque, p.torque);
  EXPECT_EQ(r.fit.method, p.fit.method);
  EXPECT_EQ(r.fit.equations, p.fit.equations);
  EXPECT_EQ(r.fit.r_squared, p.fit.r_squared);
  ASSERT_EQ(r.base.size(), 2u);
  EXPECT_EQ(r.base[0].value, p.base[0].value);  // 17 digits: the same double
  EXPECT_EQ(r.base[1].standard_error, p.base[1].standard_error);
  EXPECT_FALSE(r.base[1].significant);
  ASSERT_EQ(r.friction.size(), 2u);
  EXPECT_FALSE(r.friction[0].any());
  ASSERT_TRUE(r.friction[1].viscous.has_value());
  EXPECT_EQ(r.friction[1].viscous->value, 0.7);
  ASSERT_EQ(r.elasticity.size(), 2u);
  EXPECT_EQ(r.elasticity[1].value, 2e-3);
}

TEST(FormatsFiles, TrajectoryWritersReadBackToTheSameTrajectories) {
  const robot::RobotDescription lwr = robot::load(kRoot + "/robots/lwr4.yaml");
  sim::RandomQuinticOptions q;
  q.seed = 7;
  q.duration = 12;
  q.moving_joints = {0, 2, 3};
  q.start = sim::Vec::Constant(7, 0.1);
  q.margin = 0.2;
  q.speed_fraction = 0.4;
  const std::string qtext = sim::random_quintic_file("lwr4", 7, q, "a comment");
  EXPECT_EQ(qtext.rfind("# a comment\nformat: tauguard-trajectory-1\nkind: random_quintic\nrobot: lwr4\n", 0), 0u) << qtext;
  std::vector<robot::JointLimits> limits;
  for (const auto& j : lwr.joints) limits.push_back(j.limits);
  const sim::RandomQuinticTrajectory direct(limits, q);
  const auto read_back = sim::load_trajectory_string(qtext, "quintic.yaml", lwr);
  for (double t : {0.0, 1.7, 5.3, 11.9}) {
    const sim::Reference a = direct.at(t), b = read_back->at(t);
    for (int j = 0; j < 7; ++j) EXPECT_EQ(a.q[j], b.q[j]) << t << " " << j;
  }

  sim::FourierOptions f;
  f.base_frequency_hz = 0.2;
  f.periods = 2;
  f.q0 = sim::Vec::Zero(7);
  f.a.assign(7, {0.1, -0.1});      // sum of a = 0
  f.b.assign(7, {0.2, -0.1});      // sum of l b_l = 0.2 - 0.2 = 0
  const std::string ftext = sim::fourier_file("lwr4", 7, f, "fourier");
  const sim::FourierTrajectory fdirect(f);
  const auto fback = sim::load_trajectory_string(ftext, "fourier.yaml", lwr);
  for (double t : {0.0, 0.9, 4.1, 9.99}) {
    const sim::Reference a = fdirect.at(t), b = fback->at(t);
    for (int j = 0; j < 7; ++j) EXPECT_EQ(a.qd[j], b.qd[j]) << t << " " << j;
  }
}

}  // namespace
}  // namespace tauguard
