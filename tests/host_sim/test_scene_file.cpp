// Scene files (host_sim/scene/scene_spec.hpp): the shipped scenes load with the values they
// state, and bad files are rejected with the file, the field and the value named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "support/test_files.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"

namespace tauguard::sim {
namespace {

const std::string kRoot = TAUGUARD_SOURCE_DIR;

TEST(SceneFile, Ch5LwrLoadsAsWritten) {
  const SceneSpec s = load_scene(kRoot + "/host_sim/scenes/ch5-lwr.yaml");
  EXPECT_EQ(s.name, "ch5-lwr");
  EXPECT_EQ(s.robot, "lwr4");
  EXPECT_TRUE(std::filesystem::exists(s.robot_file)) << s.robot_file;
  EXPECT_TRUE(std::filesystem::exists(s.trajectory_file)) << s.trajectory_file;
  EXPECT_DOUBLE_EQ(s.control_period_s, 0.003);  // Table 5.6's sample time
  EXPECT_DOUBLE_EQ(s.inertial_error, 0.15);
  ASSERT_EQ(s.collisions.size(), 10u);  // Table 5.9's ten collisions
  for (const auto& c : s.collisions) EXPECT_EQ(c.link, 2);
  EXPECT_EQ(s.collisions[8].kind, "impulse");
  EXPECT_DOUBLE_EQ(s.collisions[3].peak_N, 30.0);
  EXPECT_EQ(s.controller_preset, "lwr_table5_6");
  ASSERT_EQ(s.families.count("time_variant"), 1u);
  EXPECT_EQ(s.families.at("time_variant"), (std::vector<int>{1, 2, 3}));
  // Its thresholds are the shipped fit; Table 5.9 is its reference, one entry per push.
  EXPECT_EQ(s.calibration_file, kRoot + "/host_sim/scenes/calibrations/ch5-lwr.yaml");
  EXPECT_TRUE(std::filesystem::exists(s.calibration_file));
  ASSERT_TRUE(s.reference.has_value());
  ASSERT_EQ(s.reference->families.count("time_variant"), 1u);
  const ReferenceFamily& tv = s.reference->families.at("time_variant");
  ASSERT_EQ(tv.values.size(), 10u);
  EXPECT_EQ(tv.values[0], 3.36);
  EXPECT_EQ(tv.values[9], 98.22);
  const ReferenceFamily& constant = s.reference->families.at("constant");
  EXPECT_EQ(constant.after, "time_variant");
  EXPECT_FALSE(constant.values[0].has_value());  // collision 1: missed
  EXPECT_EQ(constant.values[5], 0.42);           // collision 6: 0.42 s after the time-variant band
  EXPECT_EQ(s.reference->false_alarms.at("time_variant"), 0);
}

// The derived scenes of ch5-lwr: the published-values run and the collision-free runs.
TEST(SceneFile, DerivedScenesLayTheirFieldsOverTheBase) {
  const SceneSpec base = load_scene(kRoot + "/host_sim/scenes/ch5-lwr.yaml");
  const SceneSpec published = load_scene(kRoot + "/host_sim/scenes/ch5-lwr-table5-7.yaml");
  EXPECT_EQ(published.name, "ch5-lwr-table5-7");
  EXPECT_EQ(published.base_file, base.file);
  EXPECT_TRUE(published.calibration_file.empty());  // calibration: none
  EXPECT_EQ(published.collisions.size(), 10u);
  EXPECT_TRUE(published.reference.has_value());     // the same pushes, the same Table 5.9
  EXPECT_EQ(published.trajectory_file, base.trajectory_file);
  EXPECT_EQ(published.families, base.families);
  EXPECT_EQ(published.velocity_filter, base.velocity_filter);
  EXPECT_EQ(published.link_coulomb_Nm, base.link_coulomb_Nm);

  const SceneSpec free = load_scene(kRoot + "/host_sim/scenes/ch5-lwr-free.yaml");
  EXPECT_TRUE(free.collisions.empty());
  EXPECT_FALSE(free.reference.has_value());  // it was about the base's collisions
  EXPECT_EQ(free.seed, 2u);
  ASSERT_TRUE(free.model_seed.has_value());
  EXPECT_EQ(*free.model_seed, base.seed);    // the same robot as ch5-lwr
  EXPECT_DOUBLE_EQ(free.inertial_error, base.inertial_error);
  EXPECT_EQ(free.motor_inertia_kgm2, base.motor_inertia_kgm2);
}

// A scene file written under the build tree.
std::string write_scene(const std::string& name, const std::string& text) {
  const std::string path = tauguard::test::output_path("scene_file", name);
  tauguard::test::write_file(path, text);
  return path;
}

std::string load_error(const std::string& path) {
  try {
    load_scene(path);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " was accepted";
  return {};
}

TEST(SceneFile, DerivedSceneMergesMapsKeyByKeyAndReplacesLists) {
  const std::string ci = kRoot + "/host_sim/scenes/ci-short-lwr.yaml";
  const SceneSpec base = load_scene(ci);
  const std::string path = write_scene("derived.yaml", "format: tauguard-scene-1\nbase: " + ci +
                                                           "\nname: derived\nrobot_seed: 9\n"
                                                           "plant: {torque_sensor: {noise_Nm: 0.2}}\n"
                                                           "detector: {families: {velocity: [2]}}\n");
  const SceneSpec s = load_scene(path);
  EXPECT_EQ(s.name, "derived");
  EXPECT_EQ(s.file, path);
  EXPECT_EQ(s.robot_file, base.robot_file);            // paths stay the base's, resolved from its file
  EXPECT_EQ(s.trajectory_file, base.trajectory_file);
  EXPECT_DOUBLE_EQ(s.torque_sensor_noise_Nm, 0.2);     // this key replaced ...
  EXPECT_DOUBLE_EQ(s.torque_sensor_bias_Nm, base.torque_sensor_bias_Nm);  // ... its neighbours kept
  EXPECT_EQ(s.families, (std::map<std::string, std::vector<int>>{{"velocity", {2}}}));  // replaced whole
  EXPECT_EQ(s.seed, base.seed);
  EXPECT_EQ(s.model_seed, 9u);
  EXPECT_EQ(s.collisions.size(), base.collisions.size());
}

TEST(SceneFile, BadDerivedScenesAndReferencesAreNamed) {
  const std::string ch5 = kRoot + "/host_sim/scenes/ch5-lwr.yaml";
  const std::string head = "format: tauguard-scene-1\nbase: " + ch5 + "\nname: bad\n";

  std::string m = load_error(write_scene("loop.yaml", "format: tauguard-scene-1\nbase: loop.yaml\nname: loop\n"));
  EXPECT_NE(m.find("loop.yaml:2: base: bases nest more than 8 deep"), std::string::npos) << m;

  m = load_error(write_scene("nobase.yaml", "format: tauguard-scene-1\nbase: missing.yaml\nname: x\n"));
  EXPECT_NE(m.find("missing.yaml: cannot read the scene file"), std::string::npos) << m;

  m = load_error(write_scene("noname.yaml", "format: tauguard-scene-1\nbase: " + ch5 + "\n"));
  EXPECT_NE(m.find("name"), std::string::npos) << m;

  m = load_error(write_scene("seed.yaml", head + "robot_seed: -1\n"));
  EXPECT_NE(m.find("robot_seed: must be a whole number >= 0, got -1"), std::string::npos) << m;

  // A reference needs one entry per collision of the (merged) scene.
  m = load_error(write_scene("count.yaml", head + "reference: {source: x, families: {constant: {detected_at_s: [1, 2]}}}\n"));
  EXPECT_NE(m.find("reference.families.constant: 2 entries for the scene's 10 collisions"), std::string::npos) << m;

  const std::string ten = "[1, 2, 3, 4, 5, 6, 7, 8, 9, 10]";
  m = load_error(write_scene("family.yaml", head + "reference: {source: x, families: {constnat: {detected_at_s: " + ten + "}}}\n"));
  EXPECT_NE(m.find("reference.families.constnat: unknown family 'constnat'"), std::string::npos) << m;

  m = load_error(write_scene("value.yaml", head + "reference: {source: x, families: {constant: {detected_at_s: "
                                                  "[1, 2, 3, 4, 5, 6, 7, 8, 9, mised]}}}\n"));
  EXPECT_NE(m.find("reference.families.constant.detected_at_s[9]"), std::string::npos) << m;
  EXPECT_NE(m.find("mised"), std::string::npos) << m;

  m = load_error(write_scene("after.yaml", head + "reference: {source: x, families: {constant: {after: constant, delay_s: " +
                                               ten + "}}}\n"));
  EXPECT_NE(m.find("reference.families.constant.after: must name another family of the reference, got 'constant'"),
            std::string::npos) << m;

  m = load_error(write_scene("both.yaml", head + "reference: {source: x, families: {constant: {detected_at_s: " + ten +
                                              ", delay_s: " + ten + "}}}\n"));
  EXPECT_NE(m.find("give either 'detected_at_s' or 'delay_s'"), std::string::npos) << m;

  m = load_error(write_scene("fa.yaml", head + "reference: {source: x, false_alarms: {constant: 0.5}}\n"));
  EXPECT_NE(m.find("reference.false_alarms.constant: must be a whole number >= 0, got 0.5"), std::string::npos) << m;

  m = load_error(write_scene("collisions.yaml", head + "collisions: {kind: ramp}\n"));
  EXPECT_NE(m.find("collisions: expected a list of collisions"), std::string::npos) << m;

  // The run's tool: a rigid body, checked as a description's tool is, at its field's line.
  const std::string tool = "tool: {mass: %, com: [0, 0, 0.1], inertia_com: {xx: 0.01, yy: 0.01, zz: #, xy: 0, xz: 0, yz: 0}}\n";
  const auto with = [&](const std::string& mass, const std::string& zz) {
    std::string t = tool;
    t.replace(t.find('%'), 1, mass);
    t.replace(t.find('#'), 1, zz);
    return head + t;
  };
  m = load_error(write_scene("tool_mass.yaml", with("-1", "0.01")));
  EXPECT_NE(m.find("tool_mass.yaml:4: tool.mass: negative or not finite: -1"), std::string::npos) << m;
  m = load_error(write_scene("tool_inertia.yaml", with("1", "0.05")));
  EXPECT_NE(m.find("tool_inertia.yaml:4: tool.inertia_com:"), std::string::npos) << m;
  m = load_error(write_scene("tool_key.yaml", head + "tool: {mass: 1, com: [0, 0, 0], inertia_com: {xx: 1, yy: 1, zz: 1, xy: 0, xz: 0, yz: 0}, colour: red}\n"));
  EXPECT_NE(m.find("tool_key.yaml:4: tool.colour: unknown field 'colour' (valid: name, mass, com, inertia_com, source)"), std::string::npos) << m;
}

// Writes `body` after a valid header into a scene file under the build tree (its paths made
// absolute) and returns the loader's message.
std::string error_of(const std::string& body, const std::string& header_override = "") {
  const std::string path = tauguard::test::output_path("scene_file", "bad_scene.yaml");
  tauguard::test::write_file(
      path, tauguard::test::scene_text_for_anywhere(
                (header_override.empty() ? "format: tauguard-scene-1\nname: bad\nrobot: ../../robots/lwr4.yaml\n"
                                           "control_period_s: 0.001\ntrajectory: ../trajectories/ci_random_lwr.yaml\n"
                                         : header_override) +
                    body,
                kRoot + "/host_sim/scenes"));
  std::string msg;
  try {
    load_scene(path);
  } catch (const SceneError& e) {
    msg = e.what();
  }
  std::filesystem::remove(path);
  return msg;
}

TEST(SceneFile, BadFilesNameTheFileFieldAndValue) {
  std::string m = error_of("", "format: tauguard-scene-2\n");
  EXPECT_NE(m.find("bad_scene.yaml:1: format"), std::string::npos) << m;
  EXPECT_NE(m.find("tauguard-scene-2"), std::string::npos) << m;

  m = error_of("collisions:\n  - {kind: punch, link: 2, point_m: [0, 0, 0], start_s: 1}\n");
  EXPECT_NE(m.find("collisions[0].kind"), std::string::npos) << m;
  EXPECT_NE(m.find("punch"), std::string::npos) << m;

  m = error_of("collisions:\n  - {kind: ramp, link: 2, point_m: [0, 0, 0], start_s: 1, direction: [1, 0, 0], "
               "peak_N: -5, rise_s: 0.1, hold_s: 0, fall_s: 0.1}\n");
  EXPECT_NE(m.find("collisions[0].peak_N"), std::string::npos) << m;
  EXPECT_NE(m.find("-5"), std::string::npos) << m;

  m = error_of("collisions:\n  - {kind: impulse, link: 2, point_m: [0, 0], start_s: 1, direction: [1, 0, 0], "
               "peak_N: 5, duration_s: 0.1}\n");
  EXPECT_NE(m.find("collisions[0].point_m"), std::string::npos) << m;
  EXPECT_NE(m.find("expected 3 numbers, got 2"), std::string::npos) << m;

  m = error_of("model_error: {inertial: 1.5}\n");
  EXPECT_NE(m.find("model_error.inertial"), std::string::npos) << m;

  m = error_of("reaction: brake\n");
  EXPECT_NE(m.find("reaction"), std::string::npos) << m;
  EXPECT_NE(m.find("brake"), std::string::npos) << m;

  m = error_of("detector: {families: {constnat: [1]}}\n");
  EXPECT_NE(m.find("constnat"), std::string::npos) << m;

  m = error_of("plant: {substeps: 2.5}\n");
  EXPECT_NE(m.find("plant.substeps"), std::string::npos) << m;

  m = error_of("colisions: []\n");  // misspelt key
  EXPECT_NE(m.find("colisions"), std::string::npos) << m;

  m = error_of("controller: {kind: pi}\n");
  EXPECT_NE(m.find("controller.kind"), std::string::npos) << m;
}

TEST(SceneFile, MissingFileIsNamed) {
  try {
    load_scene("/nonexistent/scene.yaml");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tauguard::sim
