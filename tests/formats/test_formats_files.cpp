// The shared file formats read and written in one place (formats/): a shipped file read and
// written again is the same file, byte for byte, and what a writer writes its reader reads
// back to the same values.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "tauguard/formats/robot/identified_parameters.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/formats/robot/save_yaml.hpp"
#include "tauguard/formats/trajectory/fourier.hpp"
#include "tauguard/formats/trajectory/random_quintic.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"
#include "support/random_arm.hpp"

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

// What the description writer writes, load_yaml reads back to the same description: every
// number (17 digits), the frames, the friction laws, the known zeros.
void expect_same_description(const robot::RobotDescription& a, const robot::RobotDescription& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.convention, b.convention);
  EXPECT_EQ(a.gravity, b.gravity);
  ASSERT_EQ(a.dof(), b.dof());
  EXPECT_EQ(a.classical_parameters(), b.classical_parameters());
  EXPECT_EQ(a.known_zero, b.known_zero);
  EXPECT_EQ(a.lengths.size(), b.lengths.size());
  for (int i = 0; i < a.dof(); ++i) {
    const auto& ja = a.joints[static_cast<std::size_t>(i)];
    const auto& jb = b.joints[static_cast<std::size_t>(i)];
    EXPECT_LE((ja.pre.R - jb.pre.R).cwiseAbs().maxCoeff(), 1e-15) << "joint " << i + 1;
    EXPECT_LE((ja.pre.p - jb.pre.p).cwiseAbs().maxCoeff(), 1e-15) << "joint " << i + 1;
    EXPECT_LE((ja.post.R - jb.post.R).cwiseAbs().maxCoeff(), 1e-15) << "joint " << i + 1;
    EXPECT_LE((ja.post.p - jb.post.p).cwiseAbs().maxCoeff(), 1e-15) << "joint " << i + 1;
    EXPECT_EQ(ja.limits.torque, jb.limits.torque);
    EXPECT_EQ(ja.limits.position_min, jb.limits.position_min);
    EXPECT_EQ(ja.friction.coulomb_neg, jb.friction.coulomb_neg);
    EXPECT_EQ(ja.friction.lugre.has_value(), jb.friction.lugre.has_value());
    EXPECT_EQ(ja.friction.sigmoid.has_value(), jb.friction.sigmoid.has_value());
    if (ja.friction.sigmoid && jb.friction.sigmoid) {
      EXPECT_EQ(ja.friction.sigmoid->phi3, jb.friction.sigmoid->phi3);
    }
    if (ja.friction.lugre && jb.friction.lugre) {
      EXPECT_EQ(ja.friction.lugre->sigma0, jb.friction.lugre->sigma0);
    }
  }
}

TEST(FormatsFiles, DescriptionWriterReadsBackToTheSameDescription) {
  for (const char* name : {"lwr4", "puma560", "panda", "lwr4_zero_pattern"}) {
    SCOPED_TRACE(name);
    const robot::RobotDescription r = robot::load_yaml(kRoot + "/robots/" + name + ".yaml");
    std::ostringstream out;
    robot::write_yaml(out, r, {"round trip"});
    expect_same_description(r, robot::load_yaml_string(out.str(), "round-trip.yaml"));
  }
  std::mt19937_64 rng(5);
  for (int dof : {1, 3, 7, 12}) {
    SCOPED_TRACE(dof);
    const robot::RobotDescription r = test::random_arm(dof, rng);
    std::ostringstream out;
    robot::write_yaml(out, r, {});
    expect_same_description(r, robot::load_yaml_string(out.str(), "round-trip.yaml"));
  }
}

TEST(FormatsFiles, DescriptionWriterRefusesWhatIsNoDhTable) {
  const robot::RobotDescription ur5e = robot::load(kRoot + "/robots/ur5e.urdf");
  std::ostringstream out;
  try {
    robot::write_yaml(out, ur5e, {});
    FAIL() << "a URDF description was written";
  } catch (const robot::DescriptionError& e) {
    EXPECT_NE(std::string(e.what()).find("convention 'urdf'"), std::string::npos) << e.what();
  }
  robot::RobotDescription bent = robot::load_yaml(kRoot + "/robots/puma560.yaml");
  bent.joints[2].post.p.y() = 0.1;  // no DH joint has an offset along y
  try {
    robot::write_yaml(out, bent, {});
    FAIL() << "a frame that is not DH was written";
  } catch (const robot::DescriptionError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 3"), std::string::npos) << e.what();
  }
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
