// A tool held at the flange ('tool:') and a description that extends another one
// ('extends:'): the tool's inertia lands in the last link exactly as the sum of the two
// bodies' classical parameters, nothing else changes, and bad input names what is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tauguard/formats/robot/load.hpp"
#include "support/robots.hpp"

using namespace tauguard::robot;

namespace {

// Classical parameters about the link origin are additive for rigidly joined bodies: an
// independent check of the merge (which goes through the combined COM instead).
std::array<double, kParamsPerLink> classical_of(const RigidBodyInertia& b) {
  Link l;
  l.mass = b.mass;
  l.com = b.com;
  l.inertia_com = b.inertia_com;
  return l.classical();
}

// The shaft of robots/puma560_shaft.yaml, as that file gives it.
RigidBodyInertia shaft() {
  RigidBodyInertia b;
  b.mass = 2.86;
  b.com = {0, 0, 0.33};
  b.inertia_com.diagonal() << 0.069945, 0.069945, 0.00089375;
  return b;
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of_file(const std::string& path) {
  try {
    load_yaml(path);
  } catch (const DescriptionError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " loaded without error";
  return {};
}

void expect_all(const std::string& message, std::initializer_list<std::string> parts) {
  for (const auto& p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
}

// An extension of the shipped PUMA, with `tool_and_more` appended.
std::string extension(const std::string& name, const std::string& tool_and_more) {
  return "format: tauguard-robot-1\nname: " + name + "\nextends: " +
         tauguard::test::source_path("robots/puma560.yaml") + "\n" + tool_and_more;
}

const std::string kShaftTool =
    "tool:\n  mass: 2.86\n  com: [0, 0, 0.33]\n"
    "  inertia_com: {xx: 0.069945, yy: 0.069945, zz: 0.00089375, xy: 0, xz: 0, yz: 0}\n";

}  // namespace

TEST(RobotTool, ShaftAddsToTheLastLinkOnly) {
  const RobotDescription base = tauguard::test::shipped_robot("puma560");
  const RobotDescription held = tauguard::test::shipped_robot("puma560_shaft");
  ASSERT_EQ(held.dof(), base.dof());
  EXPECT_EQ(held.name, "puma560_shaft");
  EXPECT_EQ(held.convention, base.convention);
  const auto last = static_cast<std::size_t>(base.dof() - 1);
  const auto expected = [&] {
    auto c = base.links[last].classical();
    const auto s = classical_of(shaft());
    for (std::size_t p = 0; p < c.size(); ++p) c[p] += s[p];
    return c;
  }();
  const auto got = held.links[last].classical();
  for (std::size_t p = 0; p < got.size(); ++p) {
    EXPECT_NEAR(got[p], expected[p], 1e-14) << param_name(static_cast<int>(p));
  }
  EXPECT_DOUBLE_EQ(held.links[last].mass, 0.09 + 2.86);
  EXPECT_EQ(held.links[last].rotor_inertia, base.links[last].rotor_inertia);
  for (std::size_t i = 0; i < last; ++i) {
    EXPECT_EQ(held.links[i].classical(), base.links[i].classical()) << "link " << i + 1;
  }
  for (std::size_t i = 0; i < base.joints.size(); ++i) {
    EXPECT_EQ(held.joints[i].name, base.joints[i].name);
    EXPECT_EQ(held.joints[i].limits.torque, base.joints[i].limits.torque);
    EXPECT_EQ(held.joints[i].friction.coulomb_pos, base.joints[i].friction.coulomb_pos);
    EXPECT_EQ(held.joints[i].post.p, base.joints[i].post.p);
  }
}

TEST(RobotTool, MergeKeepsTheSystemsCentreOfMassAndParallelAxisInertia) {
  RigidBodyInertia a;  // two point-like masses 1 m apart on x
  a.mass = 1;
  a.com = {0, 0, 0};
  a.inertia_com = Eigen::Matrix3d::Identity() * 1e-3;
  RigidBodyInertia b = a;
  b.mass = 3;
  b.com = {1, 0, 0};
  const RigidBodyInertia c = combined(a, b);
  EXPECT_DOUBLE_EQ(c.mass, 4);
  EXPECT_DOUBLE_EQ(c.com.x(), 0.75);
  // About the common COM: 1 * 0.75^2 + 3 * 0.25^2 = 0.75 on y and z, nothing added on x.
  EXPECT_NEAR(c.inertia_com(0, 0), 2e-3, 1e-15);
  EXPECT_NEAR(c.inertia_com(1, 1), 2e-3 + 0.75, 1e-15);
  EXPECT_NEAR(c.inertia_com(2, 2), 2e-3 + 0.75, 1e-15);
  EXPECT_NEAR(c.inertia_com(0, 1), 0, 1e-15);
}

TEST(RobotTool, ToolInAFullDescriptionMergesToo) {
  const std::string base_text = [] {
    std::ifstream in(tauguard::test::source_path("robots/puma560.yaml"));
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  const RobotDescription r = load_yaml_string(base_text + kShaftTool, "puma_tool.yaml");
  const RobotDescription held = tauguard::test::shipped_robot("puma560_shaft");
  EXPECT_EQ(r.links.back().classical(), held.links.back().classical());
}

TEST(RobotTool, BadToolsAreRejectedNamingTheField) {
  auto tool_with = [](const std::string& from, const std::string& to) {
    std::string t = kShaftTool;
    return t.replace(t.find(from), from.size(), to);
  };
  const auto p1 = write_file("tool_mass.yaml", extension("puma_bad", tool_with("mass: 2.86", "mass: 0")));
  expect_all(error_of_file(p1), {p1, "tool.mass", "zero mass"});
  const auto p2 = write_file("tool_tri.yaml", extension("puma_bad", tool_with("zz: 0.00089375", "zz: 0.5")));
  expect_all(error_of_file(p2), {p2, "tool.inertia_com", "triangle inequality"});
  const auto p3 = write_file("tool_key.yaml", extension("puma_bad", kShaftTool + "  lumped: \"no\"\n"));
  expect_all(error_of_file(p3), {p3, "lumped"});
  const auto p4 = write_file("tool_com.yaml", extension("puma_bad", tool_with("[0, 0, 0.33]", "[0, 0.33]")));
  expect_all(error_of_file(p4), {p4, "tool.com"});
}

TEST(RobotTool, BadExtensionsNameTheFileAndTheField) {
  const auto missing = write_file("ext_missing.yaml", "format: tauguard-robot-1\nname: x\nextends: no_such_robot.yaml\n");
  expect_all(error_of_file(missing), {missing, "extends", "no_such_robot.yaml", "cannot open"});
  const auto same = write_file("ext_same.yaml", extension("puma560", kShaftTool));
  expect_all(error_of_file(same), {same, "name", "must differ", "'puma560'"});
  const auto joints = write_file("ext_joints.yaml", extension("puma_x", "joints: []\n"));
  expect_all(error_of_file(joints), {joints, "joints"});
  const auto urdf = write_file("ext_urdf.yaml", "format: tauguard-robot-1\nname: x\nextends: arm.urdf\n");
  expect_all(error_of_file(urdf), {urdf, "extends", "URDF"});
  const auto cycle = write_file("ext_cycle.yaml", "format: tauguard-robot-1\nname: x\nextends: ext_cycle.yaml\n");
  expect_all(error_of_file(cycle), {cycle, "extends", "levels of 'extends'"});
  // An error inside the base is reported with the base's own file and field.
  const auto bad_base = write_file("ext_bad_base.yaml", "format: tauguard-robot-1\nname: b\ngravity: [0, 0]\n");
  const auto child = write_file("ext_child.yaml", "format: tauguard-robot-1\nname: c\nextends: ext_bad_base.yaml\n");
  expect_all(error_of_file(child), {child, "extends", "in the base description", bad_base, "gravity"});
}
