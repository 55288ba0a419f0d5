// Scene files (host_sim/scene/scene_spec.hpp): the shipped scenes load with the values they
// state, and bad files are rejected with the file, the field and the value named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scene/scene_spec.hpp"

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
}

// Writes `body` after a valid header into a scene file beside the shipped ones (so that
// relative paths resolve) and returns the loader's message.
std::string error_of(const std::string& body, const std::string& header_override = "") {
  const std::string path = kRoot + "/host_sim/scenes/.test_bad_scene.yaml";
  {
    std::ofstream f(path);
    f << (header_override.empty() ? "format: tauguard-scene-1\nname: bad\nrobot: ../../robots/lwr4.yaml\n"
                                    "control_period_s: 0.001\ntrajectory: ../trajectories/ci_random_lwr.yaml\n"
                                  : header_override)
      << body;
  }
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
  EXPECT_NE(m.find(".test_bad_scene.yaml:1: format"), std::string::npos) << m;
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
