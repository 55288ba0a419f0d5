// A tool is a property of the run, not a new robot (issue 22): the scene's `tool` goes into the
// plant, the controller's model and the detector's Parameters::payload, and the detector adds
// it through the generated payload regressors. The thesis's Section 5.4.2 shaft two ways: the
// robot puma560_shaft (robots/puma560_shaft.yaml, the shaft folded into its generated model)
// against the robot puma560 with the same shaft as the scene's tool. Same plant, same motion,
// same strikes: the residuals must agree to the arithmetic's rounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "support/test_files.hpp"
#include "tauguard/calibration/fit/replay/replay.hpp"
#include "tauguard/formats/log/log_reader.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/formats/robot/payload.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"
#include "tauguard/host_sim/scene/run_scene.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"

namespace tauguard::sim {
namespace {

const std::string kRoot = TAUGUARD_SOURCE_DIR;

robot::RigidBodyInertia shaft() {  // robots/puma560_shaft.yaml's tool
  robot::RigidBodyInertia b;
  b.mass = 2.86;
  b.com = {0, 0, 0.33};
  b.inertia_com = Eigen::Vector3d(0.069945, 0.069945, 0.00089375).asDiagonal();
  return b;
}

RunResult run(bool as_tool, bool fixed_point, const std::string& log_file = "", double duration_s = 0) {
  SceneSpec s = load_scene(kRoot + "/host_sim/scenes/ch5-puma-shaft.yaml");
  const auto shaft_robot = robot::load(kRoot + "/robots/puma560_shaft.yaml");
  const auto motion = load_trajectory(s.trajectory_file, shaft_robot);  // the file names puma560_shaft
  if (as_tool) {
    s.robot_file = kRoot + "/robots/puma560.yaml";
    s.robot = "puma560";
    s.tool = shaft();
  }
  RunOptions o;
  o.progress = false;
  o.fixed_point = fixed_point;
  o.trajectory = motion.get();
  o.trace_points = 1 << 30;  // every cycle
  o.log_file = log_file;
  o.duration_s = duration_s;
  return run_scene(s, o);
}

void expect_same_run(bool fixed_point, double tolerance) {
  const RunResult robot = run(false, fixed_point);
  const RunResult tool = run(true, fixed_point);
  ASSERT_EQ(robot.trace.samples().size(), tool.trace.samples().size());
  ASSERT_GT(robot.trace.samples().size(), 6000u);
  double diff = 0, largest = 0;
  for (std::size_t k = 0; k < robot.trace.samples().size(); ++k) {
    for (int j = 0; j < 6; ++j) {
      const double a = robot.trace.samples()[k].r[j], b = tool.trace.samples()[k].r[j];
      diff = std::max(diff, std::fabs(a - b));
      largest = std::max(largest, std::fabs(a));
    }
  }
  EXPECT_GT(largest, 20.0) << "the strikes should move r by tens of N m";
  EXPECT_LT(diff, tolerance) << "the tool as run parameters differs from the robot generated with it";
  // The same decisions, family by family (with the default thresholds both strikes fall in
  // alarms the model error raises: docs/results/host-sim.md, "ch5-puma-shaft").
  ASSERT_EQ(robot.score.summary.size(), tool.score.summary.size());
  for (std::size_t f = 0; f < robot.score.summary.size(); ++f) {
    EXPECT_EQ(robot.score.summary[f].detected, tool.score.summary[f].detected) << f;
    EXPECT_EQ(robot.score.summary[f].false_alarms, tool.score.summary[f].false_alarms) << f;
  }
}

// The trace holds floats (1e-5 N m at 100 N m): measured 6e-16 N m in double, 8.4e-5 N m in
// Q20 (the two models round in their own formats).
TEST(SceneTool, ShaftAsTheRunsToolEqualsTheRobotGeneratedWithItDouble) { expect_same_run(false, 1e-4); }
TEST(SceneTool, ShaftAsTheRunsToolEqualsTheRobotGeneratedWithItFixed) { expect_same_run(true, 1e-3); }

// A log of a run with a tool names it in its header ('tool'), and the replay (what
// tauguard-calibrate fits on) takes it as the detector's payload: the run's residuals again.
TEST(SceneTool, TheLogNamesTheToolAndItsReplayUsesIt) {
  const std::string log_file = tauguard::test::output_path("scene_tool", "shaft_as_tool.csv");
  const RunResult run_with_tool = run(true, false, log_file, 1.5);
  calibration::LogReadOptions ro;
  const calibration::Log log = calibration::read_log(log_file, ro);
  EXPECT_EQ(log.header.meta("tool"), robot::payload_text(robot::detector_payload(shaft())));
  EXPECT_EQ(log.header.meta("tool"), "mass=2.86 com=0,0,0.33 inertia_com=0.069945,0,0,0.069945,0,0.00089375");
  const calibration::Series replayed = calibration::replay(log, nullptr, {});
  ASSERT_EQ(replayed.rows, static_cast<int>(run_with_tool.trace.samples().size()));
  double worst = 0, peak = 0;
  for (int k = 0; k < replayed.rows; ++k) {
    for (int j = 0; j < 6; ++j) {
      const double a = run_with_tool.trace.samples()[static_cast<std::size_t>(k)].r[static_cast<std::size_t>(j)];
      worst = std::max(worst, std::fabs(a - replayed.at(replayed.r, k, j)));
      peak = std::max(peak, std::fabs(a));
    }
  }
  EXPECT_GT(peak, 0.1);
  EXPECT_LT(worst, 1e-6 * peak + 1e-9);  // traced as float
  // A header tool that is no rigid body is refused, naming the log and the field.
  try {
    robot::payload_from_text("mass=-2 com=0,0,0 inertia_com=1,0,0,1,0,1", "run.csv: header 'tool'");
    ADD_FAILURE() << "a negative mass was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "run.csv: header 'tool': mass: negative or not finite: -2");
  }
  try {
    robot::payload_from_text("mass=2 com=0,0 inertia_com=1,0,0,1,0,1", "run.csv: header 'tool'");
    ADD_FAILURE() << "a com of two numbers was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "run.csv: header 'tool': com: expected 3 numbers, got 2");
  }
}

// Without the tool in the detector, the same plant is a model error of tens of N m (what
// the payload parameters remove): the detector of puma560 without Parameters::payload.
TEST(SceneTool, TheShaftUnknownToTheDetectorIsALargeModelError) {
  SceneSpec s = load_scene(kRoot + "/host_sim/scenes/ch5-puma-shaft.yaml");
  const auto motion = load_trajectory(s.trajectory_file, robot::load(kRoot + "/robots/puma560_shaft.yaml"));
  s.robot = "puma560";  // the plant keeps the shaft (robot_file), the detector's model does not
  s.collisions.clear();
  RunOptions o;
  o.progress = false;
  o.trajectory = motion.get();
  const RunResult r = run_scene(s, o);
  double largest = 0;
  for (const auto& sample : r.trace.samples()) largest = std::max(largest, double(std::fabs(sample.r[1])));
  EXPECT_GT(largest, 10.0);
}

}  // namespace
}  // namespace tauguard::sim
