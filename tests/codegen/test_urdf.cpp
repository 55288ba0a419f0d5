// URDF input: the LWR as URDF gives the same dynamics as its modified-DH description; the
// chain is chosen in a tree (base_link, tip_link); fixed joints merge inertia as KDL sees the
// same bodies; branched trees without a tip, bad chain ends, moving joints off the chain and
// non-revolute joints are rejected naming the file, joint and value; the UR5e as published.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <numbers>
#include <random>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "support/kdl_urdf.hpp"
#include "support/model_eval.hpp"
#include "support/robots.hpp"
#include "support/test_files.hpp"

using namespace tauguard;

namespace {

std::string error_of(const std::string& xml, const std::string& overrides = "", const robot::UrdfChain& chain = {}) {
  try {
    robot::load_urdf_string(xml, "arm.urdf", overrides, chain);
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
                  const std::string& child, const std::string& xyz = "0 0 0", const std::string& rpy = "0 0 0",
                  const std::string& axis = "0 0 1") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/><axis xyz=\"" + axis +
         "\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"10\"/></joint>\n";
}

// A link whose inertia tensor is given in axes turned by `rpy` (as URDF allows).
std::string link_rpy(const std::string& name, double mass, const std::string& com, const std::string& rpy,
                     const std::string& inertia) {
  return "<link name=\"" + name + "\"><inertial><origin xyz=\"" + com + "\" rpy=\"" + rpy + "\"/><mass value=\"" +
         std::to_string(mass) + "\"/><inertia " + inertia + "/></inertial></link>\n";
}

const std::string kDiag = "ixx=\"0.01\" iyy=\"0.01\" ixz=\"0\" ixy=\"0\" iyz=\"0\" izz=\"0.01\"";

// An overrides file with an acceleration limit for each joint and `head` (chain fields) on top.
std::string write_overrides(const std::vector<std::string>& joints, const std::string& head = "",
                            const std::string& file = "overrides.yaml") {
  const std::string path = test::output_path("test_urdf", file);
  std::ofstream out(path);
  out << "format: tauguard-urdf-overrides-1\n" << head << "joints:\n";
  for (const auto& j : joints) out << "  - {name: " << j << ", acceleration_rad_s2: 5}\n";
  return path;
}

// Full tensors that are physically consistent (positive-definite, triangle inequality).
const std::string kFull = "ixx=\"0.02\" iyy=\"0.025\" izz=\"0.03\" ixy=\"0.001\" ixz=\"-0.002\" iyz=\"0.0015\"";
const std::string kSmall = "ixx=\"0.004\" iyy=\"0.003\" izz=\"0.005\" ixy=\"-0.0002\" ixz=\"0.0001\" iyz=\"0.0003\"";

// Three revolute joints (one on a slanted axis) with bodies rigidly attached every way URDF
// allows: a bracket between two moving joints, a sensor hanging off a moving link on a side
// branch, a tool and a massless tool frame beyond the last joint, all with turned inertia
// axes and turned joint origins; and bodies on the fixed base (a mounted base link, a
// camera on it) that must not count.
std::string merge_arm(bool with_sensor = true) {
  return "<robot name=\"merge_arm\">" + std::string("<link name=\"world\"/>") +
         joint("mount", "fixed", "world", "base", "0.1 0 0.3", "0.3 -0.2 0.5") + link("base", 5, "0 0 0.1", kFull) +
         joint("camera_mount", "fixed", "base", "camera", "0.2 0.1 0.4", "0 0.3 0") +
         link("camera", 0.7, "0 0 0", kSmall) +
         joint("j1", "revolute", "base", "l1", "0 0 0.2") +
         link_rpy("l1", 2, "0.05 0.01 0.1", "0.4 0.1 -0.3", kFull) +
         joint("bracket", "fixed", "l1", "b1", "0.1 0.02 0.15", "1.2 0 0.7") +
         link_rpy("b1", 1.5, "0.02 -0.01 0.03", "-0.5 0.2 0.1", kSmall) +
         (with_sensor ? joint("sensor_mount", "fixed", "l1", "sensor", "-0.05 0.03 0.05", "0 0.9 0") +
                            link_rpy("sensor", 0.4, "0.01 0 0.02", "0.2 0 0", kSmall)
                      : std::string()) +
         joint("j2", "revolute", "b1", "l2", "0 0.05 0.1", "-1.5707963267948966 0 0", "0.6 0 0.8") +
         link_rpy("l2", 1.2, "0.15 0 0.01", "0 0 0.25", kFull) +
         joint("j3", "revolute", "l2", "l3", "0.3 0 0", "0 0.2 0", "1 0 0") + link("l3", 0.8, "0.05 0.01 0", kSmall) +
         joint("flange", "fixed", "l3", "tool", "0.1 0 0", "0 1.5707963267948966 0") +
         link_rpy("tool", 0.5, "0 0 0.05", "0.1 0.2 0.3", kSmall) +
         joint("tcp_frame", "fixed", "tool", "tcp", "0 0 0.1") +
         "<link name=\"tcp\"/></robot>";
}

const std::vector<std::string> kMergeJoints = {"j1", "j2", "j3"};

// tau, M and g of a derived model against KDL's tree of the same URDF text.
double worst_against_kdl(const dynamics::DerivedModel& model, const test::UrdfKdlTree& kdl, unsigned seed) {
  test::ModelEval e(model);
  const int n = model.robot.dof();
  std::mt19937_64 rng(seed);
  auto u = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  double worst = 0;
  for (int s = 0; s < 30; ++s) {
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) {
      q(i) = u(-3, 3);
      qd(i) = u(-2, 2);
      qdd(i) = u(-5, 5);
    }
    worst = std::max(worst,
                     test::relative_error(e("inverse_dynamics", q, qd, qdd), kdl.inverse_dynamics(q, qd, qdd), 1e-12));
    worst = std::max(worst, test::relative_error(e.matrix("mass_matrix", n, q), kdl.mass_matrix(q), 1e-12));
    worst = std::max(worst, test::relative_error(e("gravity", q), kdl.gravity(q), 1e-12));
  }
  return worst;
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
  expect_all(error_of(xml), {"arm.urdf", "link 'base'", "not a serial chain", "'left'", "'right'", "tip_link"});
}

TEST(Urdf, PrismaticJointIsRejected) {
  const std::string xml = "<robot name=\"slide\">" + link("base", 1, "0 0 0", kDiag) +
                          joint("slider", "prismatic", "base", "a") + link("a", 1, "0 0 0", kDiag) + "</robot>";
  expect_all(error_of(xml), {"arm.urdf", "joint 'slider'", "unsupported joint type 'prismatic'"});
}

TEST(Urdf, MissingAccelerationLimitNamesTheJointAndTheRemedy) {
  const std::string xml = "<robot name=\"arm\">" + link("base", 1, "0 0 0", kDiag) +
                          joint("j1", "revolute", "base", "a") + link("a", 1, "0 0 0", kDiag) + "</robot>";
  expect_all(error_of(xml), {"arm.urdf", "joint 'j1'", "acceleration", "overrides"});
}

TEST(Urdf, NotUrdfIsReported) { expect_all(error_of("<robot"), {"arm.urdf", "not a valid URDF"}); }

TEST(Urdf, FixedJointsMergeAsKdlSeesTheSameBodies) {
  // KDL keeps every URDF link a body of its own (fixed joints as fixed segments, the sensor
  // as a branch of its tree); tauguard merges them into three links. Same dynamics.
  const std::string xml = merge_arm();
  const auto model = dynamics::derive(robot::load_urdf_string(xml, "merge_arm.urdf", write_overrides(kMergeJoints)));
  ASSERT_EQ(model.robot.dof(), 3);
  // 2 + 1.5 + 0.4 kg on the first link, the tool's 0.5 kg on the last: nothing of the base.
  EXPECT_DOUBLE_EQ(model.robot.links[0].mass, 3.9);
  EXPECT_DOUBLE_EQ(model.robot.links[2].mass, 1.3);
  const test::UrdfKdlTree kdl(xml, "world", kMergeJoints, model.robot.gravity);
  EXPECT_EQ(kdl.segments(), 9);
  const double worst = worst_against_kdl(model, kdl, 3);
  EXPECT_LT(worst, 1e-9);
  std::cout << "fixed-joint merge against KDL's tree: largest relative error " << worst << "\n";
}

TEST(Urdf, KdlComparisonSeesABodyLeftOut) {
  // The check above can fail: KDL without the sensor on its side branch disagrees.
  const auto model =
      dynamics::derive(robot::load_urdf_string(merge_arm(), "merge_arm.urdf", write_overrides(kMergeJoints)));
  const test::UrdfKdlTree without_sensor(merge_arm(false), "world", kMergeJoints, model.robot.gravity);
  EXPECT_GT(worst_against_kdl(model, without_sensor, 3), 1e-3);
}

TEST(Urdf, TheTipCanBeTheLastLinkOrAFrameBeyondIt) {
  // Default tip: the end of the branch with moving joints (l3); tool and tcp merge into it.
  // Naming l3, tool or tcp as the tip (by the caller or in the overrides file) is the same robot.
  const auto by_default = robot::load_urdf_string(merge_arm(), "merge_arm.urdf", write_overrides(kMergeJoints));
  for (const std::string tip : {"l3", "tool", "tcp"}) {
    const auto chosen =
        robot::load_urdf_string(merge_arm(), "merge_arm.urdf", write_overrides(kMergeJoints), {"world", tip});
    EXPECT_EQ(chosen.classical_parameters(), by_default.classical_parameters()) << tip;
    const auto from_file = robot::load_urdf_string(
        merge_arm(), "merge_arm.urdf", write_overrides(kMergeJoints, "base_link: world\ntip_link: " + tip + "\n"));
    EXPECT_EQ(from_file.classical_parameters(), by_default.classical_parameters()) << tip;
  }
  // Starting at 'base' instead of 'world' moves nothing but the mount's transform into j1.
  const auto from_base =
      robot::load_urdf_string(merge_arm(), "merge_arm.urdf", write_overrides(kMergeJoints), {"base", ""});
  EXPECT_EQ(from_base.classical_parameters(), by_default.classical_parameters());
  EXPECT_EQ(from_base.joints[0].pre.p, Eigen::Vector3d(0, 0, 0.2));
  EXPECT_NE(by_default.joints[0].pre.p, Eigen::Vector3d(0, 0, 0.2));
}

namespace {

// base carries two arms: left (one joint) and right (two joints, to r2, with a tool on r2).
std::string two_arms() {
  return "<robot name=\"two_arms\">" + link("base", 1, "0 0 0", kDiag) + joint("left", "revolute", "base", "l") +
         link("l", 1, "0 0 0.1", kDiag) + joint("right", "revolute", "base", "r", "0 0.5 0") +
         link("r", 2, "0 0 0.1", kDiag) + joint("right2", "revolute", "r", "r2", "0 0 0.3", "1.5707963267948966 0 0") +
         link("r2", 3, "0.1 0 0", kDiag) + joint("r_tool", "fixed", "r2", "r_tool_link", "0.2 0 0") +
         link("r_tool_link", 0.5, "0 0 0", kDiag) + "</robot>";
}

}  // namespace

TEST(Urdf, TipLinkChoosesOneBranchOfATree) {
  const auto r = robot::load_urdf_string(two_arms(), "two_arms.urdf", write_overrides({"right", "right2"}),
                                         {"", "r_tool_link"});
  ASSERT_EQ(r.dof(), 2);
  EXPECT_EQ(r.joints[0].name, "right");
  EXPECT_EQ(r.joints[1].name, "right2");
  // The left arm hangs from the fixed base: nothing of it is in the right arm's links.
  EXPECT_DOUBLE_EQ(r.links[0].mass, 2.0);
  EXPECT_DOUBLE_EQ(r.links[1].mass, 3.5);
  EXPECT_EQ(r.joints[0].pre.p, Eigen::Vector3d(0, 0.5, 0));
  // The other arm, and a chain that starts part-way up the right one.
  const auto left = robot::load_urdf_string(two_arms(), "two_arms.urdf", write_overrides({"left"}), {"", "l"});
  ASSERT_EQ(left.dof(), 1);
  EXPECT_EQ(left.joints[0].name, "left");
  const auto upper = robot::load_urdf_string(two_arms(), "two_arms.urdf", write_overrides({"right2"}), {"r", "r2"});
  ASSERT_EQ(upper.dof(), 1);
  EXPECT_EQ(upper.joints[0].name, "right2");
  EXPECT_DOUBLE_EQ(upper.links[0].mass, 3.5);
}

TEST(Urdf, BranchedTreeWithoutATipNamesTheBranchesAndTheRemedy) {
  expect_all(error_of(two_arms()), {"arm.urdf", "link 'base'", "not a serial chain", "'left'", "'right'",
                                    "tip_link", "tauguard-urdf-overrides-1"});
}

TEST(Urdf, TipOrBaseThatIsNoLinkIsNamed) {
  expect_all(error_of(two_arms(), "", {"", "r_tol_link"}),
             {"arm.urdf", "tip_link 'r_tol_link'", "no link of that name"});
  expect_all(error_of(two_arms(), "", {"bse", "r2"}), {"arm.urdf", "base_link 'bse'", "no link of that name"});
  // Written in the overrides file, the message says where.
  const std::string file = write_overrides({"right"}, "tip_link: hand\n", "bad_tip.yaml");
  expect_all(error_of(two_arms(), file), {"arm.urdf", "tip_link 'hand'", "bad_tip.yaml", "no link of that name"});
}

TEST(Urdf, TipNotBelowTheBaseIsRejected) {
  expect_all(error_of(two_arms(), "", {"r", "l"}),
             {"arm.urdf", "tip_link 'l'", "not below the base link 'r'"});
  expect_all(error_of(two_arms(), "", {"r2", "r2"}), {"arm.urdf", "from 'r2' to 'r2'", "no revolute joint"});
}

TEST(Urdf, TipGivenTwiceMustAgree) {
  const std::string file = write_overrides({"right", "right2"}, "tip_link: r2\n", "tip_r2.yaml");
  expect_all(error_of(two_arms(), file, {"", "l"}), {"tip_r2.yaml", "tip_link", "'r2'", "'l'"});
  // Agreeing is fine.
  EXPECT_EQ(robot::load_urdf_string(two_arms(), "two_arms.urdf", file, {"", "r2"}).dof(), 2);
}

TEST(Urdf, MovingJointOffTheChosenChainIsRejected) {
  // Choosing r as the tip would leave right2 (and r2's 3.5 kg) out of a model whose link r
  // carries them: refused, naming the joint, its type and where it hangs.
  expect_all(error_of(two_arms(), "", {"", "r"}),
             {"arm.urdf", "joint 'right2' (revolute)", "off the chain from 'base' to 'r'", "link 'r'"});
  // A prismatic joint on a side branch of a moving link: the same, with its type.
  const std::string xml = "<robot name=\"gripper\">" + link("base", 1, "0 0 0", kDiag) +
                          joint("j1", "revolute", "base", "a") + link("a", 1, "0 0 0.1", kDiag) +
                          joint("finger", "prismatic", "a", "f") + link("f", 0.1, "0 0 0", kDiag) +
                          joint("flange", "fixed", "a", "tool0") + "<link name=\"tool0\"/></robot>";
  expect_all(error_of(xml, "", {"", "tool0"}), {"arm.urdf", "joint 'finger' (prismatic)", "off the chain"});
}

TEST(Urdf, ContinuousJointGetsOneTurnOfRange) {
  const std::string xml = "<robot name=\"spin\">" + link("base", 1, "0 0 0", kDiag) +
                          joint("spin", "continuous", "base", "a") + link("a", 1, "0 0 0", kDiag) + "</robot>";
  const auto r = robot::load_urdf_string(xml, "spin.urdf", write_overrides({"spin"}));
  EXPECT_EQ(r.joints[0].limits.position_min, -std::numbers::pi);
  EXPECT_EQ(r.joints[0].limits.position_max, std::numbers::pi);
}

namespace {

std::string ur5e_text() { return test::read_file(test::source_path("robots/ur5e.urdf")); }
std::string ur5e_overrides() { return test::source_path("robots/ur5e_urdf_overrides.yaml"); }
const std::vector<std::string> kUr5eJoints = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                              "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};

// Every right angle of the UR5e's joint origins and inertial frames written as 1.5708 (as a
// hand-written URDF or DH table would), instead of the published 1.570796327,
// 1.570796326589793 and 1.570796326794897.
std::string ur5e_rounded() {
  std::string xml = ur5e_text();
  int replaced = 0;
  for (const std::string published : {"1.570796327 ", "1.570796326589793 ", "1.570796326794897 "}) {
    for (const std::string sign : {"", "-"}) {
      const std::string attribute = "rpy=\"" + sign + published;
      for (auto at = xml.find(attribute); at != std::string::npos; at = xml.find(attribute, at)) {
        xml.replace(at, attribute.size(), "rpy=\"" + sign + "1.5708 ");
        ++replaced;
      }
    }
  }
  // The upper arm's, wrist 2's and wrist 3's joint origins; the shoulder's, wrist 1's and
  // wrist 2's inertial frames.
  EXPECT_EQ(replaced, 6);
  return xml;
}

}  // namespace

TEST(UrdfUr5e, LoadsAsPublished) {
  const auto r = robot::load_urdf(test::source_path("robots/ur5e.urdf"), ur5e_overrides());
  ASSERT_EQ(r.dof(), 6);
  double mass = 0;
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(r.joints[static_cast<std::size_t>(i)].name, kUr5eJoints[static_cast<std::size_t>(i)]);
    mass += r.links[static_cast<std::size_t>(i)].mass;
  }
  // physical_parameters.yaml: 3.761 + 8.058 + 2.846 + 1.37 + 1.3 + 0.365 kg; the base's 4 kg
  // sits on the fixed base, the frames beyond wrist_3_link are massless.
  EXPECT_NEAR(mass, 17.7, 1e-12);
  EXPECT_EQ(r.links[5].name, "wrist_3_link");
  // The shoulder's tensor is published in axes rolled by pi/2: in the link's axes its yy and
  // zz swap and yz changes sign.
  const Eigen::Matrix3d& I = r.links[0].inertia_com;
  EXPECT_NEAR(I(1, 1), 0.00657286, 1e-15);
  EXPECT_NEAR(I(2, 2), 0.00648091, 1e-15);
  EXPECT_NEAR(I(1, 2), -0.00049994, 1e-15);
  EXPECT_EQ(r.links[1].com, Eigen::Vector3d(-0.2125, 0.0, 0.11336));
  EXPECT_EQ(r.joints[2].pre.p, Eigen::Vector3d(-0.425, 0, 0));
  EXPECT_EQ(r.joints[4].pre.p.z(), -2.044881182297852e-11);  // as published, not rounded away
}

TEST(UrdfUr5e, DefaultChainIsTheOneTheOverridesFileNames) {
  // Without base_link/tip_link: the root 'world' and the end of the moving branch
  // (wrist_3_link, with flange, tool0 and ft_frame merged). The file's base_link..tool0 is
  // the same robot.
  const auto chosen = robot::load_urdf(test::source_path("robots/ur5e.urdf"), ur5e_overrides());
  const auto by_default =
      robot::load_urdf_string(ur5e_text(), "ur5e.urdf", write_overrides(kUr5eJoints, "", "ur5e_no_chain.yaml"));
  EXPECT_EQ(by_default.classical_parameters(), chosen.classical_parameters());
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(by_default.joints[static_cast<std::size_t>(i)].pre.R, chosen.joints[static_cast<std::size_t>(i)].pre.R);
    EXPECT_EQ(by_default.joints[static_cast<std::size_t>(i)].pre.p, chosen.joints[static_cast<std::size_t>(i)].pre.p);
  }
}

TEST(UrdfUr5e, DerivedModelAgreesWithKdlFromTheUrdf) {
  const auto model = dynamics::derive(robot::load_urdf(test::source_path("robots/ur5e.urdf"), ur5e_overrides()));
  const test::UrdfKdlTree kdl(ur5e_text(), "base_link", kUr5eJoints, model.robot.gravity);
  EXPECT_LT(worst_against_kdl(model, kdl, 4), 1e-9);
}

TEST(UrdfUr5e, RightAnglesWrittenAs1_5708KeepTheBaseParameters) {
  // pi/2 written 1.5708 tilts three joint frames by 3.7e-6 rad. The base parameters are
  // those of the published geometry: same count, same parameters kept and regrouped.
  const std::string overrides = ur5e_overrides();
  const auto published = dynamics::find_base_parameters(robot::load_urdf_string(ur5e_text(), "ur5e.urdf", overrides));
  const auto rounded_robot = robot::load_urdf_string(ur5e_rounded(), "ur5e_rounded.urdf", overrides);
  const auto rounded = dynamics::find_base_parameters(rounded_robot);
  EXPECT_EQ(published.independent.size(), 40u);
  EXPECT_EQ(rounded.independent, published.independent);
  EXPECT_EQ(rounded.dropped, published.dropped);
  EXPECT_EQ(rounded.numeric_rank, published.numeric_rank);
  // The rounding really is there (a dependent column leaves more than the old 1e-7) and
  // well below the tolerance; the weakest kept column is far above it.
  EXPECT_GT(rounded.largest_dropped_residual, 1e-6);
  EXPECT_LT(rounded.largest_dropped_residual, 1e-4 / 5);
  EXPECT_GT(rounded.smallest_kept_residual, 0.1);
  // The failure the tolerance removes: at the machine-precision 1e-7 it had, the rounded
  // description has a base parameter more than the published one (41).
  dynamics::BaseParameterOptions machine_precision;
  machine_precision.tolerance = 1e-7;
  EXPECT_GT(dynamics::find_base_parameters(rounded_robot, machine_precision).independent.size(),
            published.independent.size());
  // What the regrouping costs on the rounded robot: Y_b theta_b against its own tau.
  const auto model = dynamics::derive(rounded_robot);
  test::ModelEval e(model);
  std::mt19937_64 rng(5);
  double worst = 0;
  for (int s = 0; s < 20; ++s) {
    Eigen::VectorXd q(6), qd(6), qdd(6);
    for (int i = 0; i < 6; ++i) {
      q(i) = std::uniform_real_distribution<double>(-3, 3)(rng);
      qd(i) = std::uniform_real_distribution<double>(-3, 3)(rng);
      qdd(i) = std::uniform_real_distribution<double>(-3, 3)(rng);
    }
    const Eigen::MatrixXd Y = e.matrix("base_regressor", 6, q, qd, qdd);
    worst = std::max(worst, test::relative_error(Y * model.base.values, e("inverse_dynamics", q, qd, qdd), 1e-12));
  }
  std::cout << "UR5e with 1.5708: Y_b theta_b against tau, largest relative difference " << worst << "\n";
  EXPECT_LT(worst, 1e-4);
}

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
