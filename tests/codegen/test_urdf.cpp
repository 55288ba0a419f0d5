// URDF input: the LWR as URDF gives the same dynamics as its modified-DH description;
// fixed joints merge inertia; non-serial chains and non-revolute joints are rejected.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "support/model_eval.hpp"
#include "support/robots.hpp"
#include "support/test_files.hpp"

using namespace tauguard;

namespace {

std::string error_of(const std::string& xml, const std::string& overrides = "") {
  try {
    robot::load_urdf_string(xml, "arm.urdf", overrides);
  } catch (const robot::DescriptionError& e) {
    return e.what();
  }
  ADD_FAILURE() << "loaded without error";
  return {};
}

void expect_all(const std::string& message, std::initializer_list<const char*> parts) {
  for (const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
}

std::string link(const std::string& name, double mass, const std::string& com, const std::string& inertia) {
  return "<link name=\"" + name + "\"><inertial><origin xyz=\"" + com + "\" rpy=\"0 0 0\"/><mass value=\"" +
         std::to_string(mass) + "\"/><inertia " + inertia + "/></inertial></link>\n";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& xyz = "0 0 0", const std::string& rpy = "0 0 0") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><origin xyz=\"" + xyz + "\" rpy=\"" + rpy +
         "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"10\"/></joint>\n";
}

const std::string kDiag = "ixx=\"0.01\" iyy=\"0.01\" ixz=\"0\" ixy=\"0\" iyz=\"0\" izz=\"0.01\"";

std::string write_overrides(const std::vector<std::string>& joints) {
  const std::string path = ::testing::TempDir() + "/tauguard_urdf_overrides.yaml";
  std::ofstream out(path);
  out << "format: tauguard-urdf-overrides-1\njoints:\n";
  for (const auto& j : joints) out << "  - {name: " << j << ", acceleration_rad_s2: 5}\n";
  return path;
}

}  // namespace

TEST(Urdf, LwrUrdfHasTheDynamicsOfTheModifiedDhDescription) {
  const auto urdf = robot::load_urdf(test::source_path("robots/lwr4.urdf"), test::source_path("robots/lwr4_urdf_overrides.yaml"));
  ASSERT_EQ(urdf.dof(), 7);
  EXPECT_EQ(urdf.joints[1].axis, Eigen::Vector3d(0, -1, 0));
  const auto a = dynamics::derive(urdf);
  const auto b = dynamics::derive(test::shipped_robot("lwr4"));
  EXPECT_EQ(a.base.independent.size(), b.base.independent.size());
  test::ModelEval ea(a), eb(b);
  std::mt19937_64 rng(9);
  for (int s = 0; s < 20; ++s) {
    Eigen::VectorXd q(7), qd(7), qdd(7);
    for (int i = 0; i < 7; ++i) {
      q(i) = std::uniform_real_distribution<double>(-2, 2)(rng);
      qd(i) = std::uniform_real_distribution<double>(-1.5, 1.5)(rng);
      qdd(i) = std::uniform_real_distribution<double>(-5, 5)(rng);
    }
    // lwr4.yaml's MDH inertia was transcribed from the URDF at 9 to 10 significant digits.
    EXPECT_LT(test::relative_error(ea.matrix("mass_matrix", 7, q), eb.matrix("mass_matrix", 7, q), 1e-12), 1e-7);
    EXPECT_LT(test::relative_error(ea("gravity", q), eb("gravity", q), 1e-12), 1e-7);
    EXPECT_LT(test::relative_error(ea("inverse_dynamics", q, qd, qdd), eb("inverse_dynamics", q, qd, qdd), 1e-12),
              1e-7);
  }
}

TEST(Urdf, FixedJointsMergeTheirInertiaIntoTheMovingLink) {
  // Link a (1 kg at x = 0.1) carries, through a fixed joint at x = 0.2 turned 90 degrees
  // about z, a body b of 2 kg with principal moments 0.001, 0.002, 0.003.
  const std::string xml = "<robot name=\"merge\">" + link("base", 1, "0 0 0", kDiag) +
                          joint("j1", "revolute", "base", "a") + link("a", 1, "0.1 0 0", kDiag) +
                          joint("fix", "fixed", "a", "b", "0.2 0 0", "0 0 1.5707963267948966") +
                          link("b", 2, "0 0 0", "ixx=\"0.001\" iyy=\"0.002\" izz=\"0.003\" ixy=\"0\" ixz=\"0\" iyz=\"0\"") +
                          "</robot>";
  const auto r = robot::load_urdf_string(xml, "merge.urdf", write_overrides({"j1"}));
  ASSERT_EQ(r.dof(), 1);
  const auto& l = r.links[0];
  EXPECT_DOUBLE_EQ(l.mass, 3.0);
  EXPECT_NEAR(l.com.x(), 0.5 / 3.0, 1e-15);
  // About the combined COM: a's 0.01 plus b's rotated moments plus the parallel-axis terms
  // 1 (0.1 - 1/6)^2 + 2 (0.2 - 1/6)^2 = 1/150 on the axes across x.
  EXPECT_NEAR(l.inertia_com(0, 0), 0.01 + 0.002, 1e-15);
  EXPECT_NEAR(l.inertia_com(1, 1), 0.01 + 0.001 + 1.0 / 150, 1e-15);
  EXPECT_NEAR(l.inertia_com(2, 2), 0.01 + 0.003 + 1.0 / 150, 1e-15);
  EXPECT_NEAR(l.inertia_com(0, 1), 0.0, 1e-15);
}

TEST(Urdf, RightAngleRotationsAreSnappedToExactValues) {
  const std::string xml = "<robot name=\"snap\">" + link("base", 1, "0 0 0", kDiag) +
                          joint("j1", "revolute", "base", "a", "0 0 0.1", "1.5707963267949 0 0") +
                          link("a", 1, "0 0 0", kDiag) + "</robot>";
  const auto r = robot::load_urdf_string(xml, "snap.urdf", write_overrides({"j1"}));
  const Eigen::Matrix3d& R = r.joints[0].pre.R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_TRUE(R(i, j) == 0.0 || R(i, j) == 1.0 || R(i, j) == -1.0) << R;
  }
  EXPECT_EQ(R(2, 1), 1.0);
}

TEST(Urdf, BranchingChainIsRejected) {
  const std::string xml = "<robot name=\"tree\">" + link("base", 1, "0 0 0", kDiag) +
                          joint("left", "revolute", "base", "l") + link("l", 1, "0 0 0", kDiag) +
                          joint("right", "revolute", "base", "r") + link("r", 1, "0 0 0", kDiag) + "</robot>";
  expect_all(error_of(xml), {"arm.urdf", "link 'base'", "not a serial chain", "left", "right"});
}

TEST(Urdf, PrismaticJointIsRejected) {
  const std::string xml = "<robot name=\"slide\">" + link("base", 1, "0 0 0", kDiag) +
                          joint("slider", "prismatic", "base", "a") + link("a", 1, "0 0 0", kDiag) + "</robot>";
  expect_all(error_of(xml), {"arm.urdf", "joint 'slider'", "unknown joint type 'prismatic'"});
}

TEST(Urdf, MissingAccelerationLimitNamesTheJointAndTheRemedy) {
  const std::string xml = "<robot name=\"arm\">" + link("base", 1, "0 0 0", kDiag) +
                          joint("j1", "revolute", "base", "a") + link("a", 1, "0 0 0", kDiag) + "</robot>";
  expect_all(error_of(xml), {"arm.urdf", "joint 'j1'", "acceleration", "overrides"});
}

TEST(Urdf, NotUrdfIsReported) { expect_all(error_of("<robot"), {"arm.urdf", "not a valid URDF"}); }

// The overrides file carries a sigmoid friction like the YAML description, checked the same way.
TEST(Urdf, OverridesCarryTheSigmoidFriction) {
  const std::string xml = "<robot name=\"arm\">" + link("base", 1, "0 0 0", kDiag) +
                          joint("j1", "revolute", "base", "a") + link("a", 1, "0 0 0", kDiag) + "</robot>";
  const auto overrides = [](const std::string& sigmoid) {
    const std::string path = test::output_path("test_urdf", "tauguard_urdf_overrides_sigmoid.yaml");
    test::write_file(path, "format: tauguard-urdf-overrides-1\njoints:\n  - {name: j1, acceleration_rad_s2: 5, sigmoid: " +
                               sigmoid + "}\n");
    return path;
  };
  const auto r = robot::load_urdf_string(xml, "arm.urdf", overrides("{phi1: 0.5, phi2: 8, phi3: 0.02}"));
  ASSERT_TRUE(r.joints[0].friction.sigmoid.has_value());
  EXPECT_EQ(r.joints[0].friction.sigmoid->phi1, 0.5);
  EXPECT_EQ(r.joints[0].friction.sigmoid->phi2, 8.0);
  EXPECT_EQ(r.joints[0].friction.sigmoid->phi3, 0.02);
  // A bad value is reported where it is written: the overrides file, its line, the joint.
  expect_all(error_of(xml, overrides("{phi1: 0.5, phi2: -8, phi3: 0.02}")),
             {"tauguard_urdf_overrides_sigmoid.yaml:3:", "joints[0] 'j1'.sigmoid.phi2", "positive", "got -8"});
  expect_all(error_of(xml, overrides("{phi1: 0.5, phi2: 8}")), {"tauguard_urdf_overrides_sigmoid.yaml", "missing field 'phi3'"});
}
