// Scenes end to end (host_sim/scene/run_scene.hpp): the CI regression scene, determinism per
// seed, and the ground-truth contact intervals against the forces the scene applies.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <filesystem>
#include <fstream>

#include "support/test_files.hpp"
#include "tauguard/host_sim/scene/campaign.hpp"
#include "tauguard/host_sim/scene/run_scene.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"

namespace tauguard::sim {
namespace {

const std::string kRoot = TAUGUARD_SOURCE_DIR;

RunOptions quiet() {
  RunOptions o;
  o.progress = false;
  return o;
}

// Loose margins on purpose: this catches a broken detector, plant or scoring, not a
// change of a few per cent in a delay.
TEST(SceneRun, CiSceneHasNoFalseAlarmOfTheConstantThresholdAndDetectsTheLargePush) {
  const SceneSpec s = load_scene(kRoot + "/host_sim/scenes/ci-short-lwr.yaml");
  const RunResult r = run_scene(s, quiet());
  ASSERT_EQ(r.score.events.size(), 1u);
  const auto& constant = r.score.summary[0];
  EXPECT_EQ(constant.false_alarms, 0);
  EXPECT_EQ(constant.detected, 1);
  ASSERT_TRUE(constant.delay_max_s.has_value());
  EXPECT_LT(*constant.delay_max_s, 0.3);
  EXPECT_EQ(r.score.summary[kCombinedColumn].detected, 1);
  EXPECT_EQ(r.score.results[0][0].candidate_joint, 4);  // the push is on link 4
  EXPECT_EQ(r.faults_seen, 0u) << "the detector's monitors fired in a scene that should not trip them";
  EXPECT_GT(r.score.collision_free_s, 8.0);
}

TEST(SceneRun, SameSeedSameRunOtherSeedOtherRun) {
  SceneSpec s = load_scene(kRoot + "/host_sim/scenes/ci-short-lwr.yaml");
  RunOptions o = quiet();
  o.duration_s = 2.0;
  const RunResult a = run_scene(s, o);
  const RunResult b = run_scene(s, o);
  ASSERT_EQ(a.trace.samples().size(), b.trace.samples().size());
  ASSERT_GT(a.trace.samples().size(), 100u);
  double diff_same = 0;
  for (std::size_t i = 0; i < a.trace.samples().size(); ++i) {
    for (int j = 0; j < 7; ++j) {
      diff_same = std::max(diff_same, double(std::fabs(a.trace.samples()[i].r[j] - b.trace.samples()[i].r[j])));
      diff_same = std::max(diff_same, double(std::fabs(a.trace.samples()[i].r_s[j] - b.trace.samples()[i].r_s[j])));
    }
  }
  EXPECT_EQ(diff_same, 0.0);
  s.seed += 1;  // other model error, other sensor noise, other random motion
  const RunResult c = run_scene(s, o);
  double diff_other = 0;
  for (std::size_t i = 0; i < a.trace.samples().size(); ++i) {
    for (int j = 0; j < 7; ++j) {
      diff_other = std::max(diff_other, double(std::fabs(a.trace.samples()[i].r_s[j] - c.trace.samples()[i].r_s[j])));
    }
  }
  EXPECT_GT(diff_other, 1e-3);
}

// robot_seed keeps the model error when the seed changes: the collision-free ch5-lwr runs
// with seeds 2 and 3 have the same residual on r to the bit (the same robot on the same
// motion; the simulated motor torque carries no measurement noise), and other torque-sensor
// noise on r_s; another robot_seed gives another residual on r.
TEST(SceneRun, RobotSeedKeepsTheModelErrorAcrossSeeds) {
  SceneSpec s = load_scene(kRoot + "/host_sim/scenes/ch5-lwr-free.yaml");
  RunOptions o = quiet();
  o.duration_s = 2.0;
  const RunResult a = run_scene(s, o);
  s.seed = 3;
  const RunResult b = run_scene(s, o);
  s.model_seed = 5;
  const RunResult c = run_scene(s, o);
  ASSERT_EQ(a.trace.samples().size(), b.trace.samples().size());
  ASSERT_GT(a.trace.samples().size(), 100u);
  double r_ab = 0, r_s_ab = 0, r_bc = 0, r_peak = 0;
  for (std::size_t i = 0; i < a.trace.samples().size(); ++i) {
    for (int j = 0; j < 3; ++j) {
      r_ab = std::max(r_ab, double(std::fabs(a.trace.samples()[i].r[j] - b.trace.samples()[i].r[j])));
      r_s_ab = std::max(r_s_ab, double(std::fabs(a.trace.samples()[i].r_s[j] - b.trace.samples()[i].r_s[j])));
      r_bc = std::max(r_bc, double(std::fabs(b.trace.samples()[i].r[j] - c.trace.samples()[i].r[j])));
      r_peak = std::max(r_peak, double(std::fabs(a.trace.samples()[i].r[j])));
    }
  }
  EXPECT_GT(r_peak, 0.1);   // a residual to compare
  EXPECT_EQ(r_ab, 0.0);     // one robot: seeds 2 and 3 ...
  EXPECT_GT(r_s_ab, 1e-3);  // ... with other sensor noise
  EXPECT_GT(r_bc, 1e-3);    // another robot
}

TEST(SceneRun, GroundTruthIntervalsAgreeWithTheAppliedForces) {
  SceneSpec s = load_scene(kRoot + "/host_sim/scenes/ci-short-lwr.yaml");
  ASSERT_EQ(s.collisions.size(), 1u);
  // Add a half-sine impulse and a clamp to the scene's ramp; each has a known interval.
  CollisionSpec impulse = s.collisions[0];
  impulse.kind = "impulse";
  impulse.peak_N = 25;
  impulse.duration_s = 0.2;
  impulse.start_s = 3.0;
  CollisionSpec clamp = s.collisions[0];
  clamp.kind = "clamp";
  clamp.peak_N = 30;
  clamp.rise_s = 0.1;
  clamp.start_s = 5.0;
  clamp.release_s = 5.6;
  s.collisions.push_back(impulse);
  s.collisions.push_back(clamp);
  RunOptions o = quiet();
  o.record_trace = false;
  const RunResult r = run_scene(s, o);
  ASSERT_EQ(r.score.events.size(), 3u);  // sorted by start
  const double T = s.control_period_s;
  const auto& e_imp = r.score.events[0];
  const auto& e_clamp = r.score.events[1];
  const auto& e_ramp = r.score.events[2];
  EXPECT_EQ(e_imp.kind, "impulse");
  EXPECT_NEAR(e_imp.start_s, 3.0, T + 1e-9);
  EXPECT_NEAR(e_imp.end_s, 3.2, T + 1e-9);
  EXPECT_NEAR(e_imp.peak_force_N, 25.0, 25.0 * 1e-3);  // sampled at the control rate
  EXPECT_EQ(e_clamp.kind, "clamp");
  EXPECT_NEAR(e_clamp.start_s, 5.0, T + 1e-9);
  EXPECT_NEAR(e_clamp.end_s, 5.6, T + 1e-9);
  EXPECT_DOUBLE_EQ(e_clamp.peak_force_N, 30.0);
  EXPECT_EQ(e_ramp.kind, "ramp");
  EXPECT_NEAR(e_ramp.start_s, 8.5, T + 1e-9);
  EXPECT_NEAR(e_ramp.end_s, 8.5 + 0.1 + 0.3 + 0.1, T + 1e-9);
  EXPECT_DOUBLE_EQ(e_ramp.peak_force_N, 40.0);
  // 40 N across link 4 at 0.2 m from joint 4's axis: 8 N m on joint 4, more on joint 1's
  // longer lever; the recorded peak is the largest over the joints.
  EXPECT_GE(e_ramp.peak_joint_torque_Nm, 8.0 * 0.99);
}

// The reaction after a detection lowers the force of a clamping contact: without it the
// robot keeps pushing into the chest to follow its path; 'stop' holds where the collision
// was declared, 'gravity' lets the arm give way.
TEST(SceneRun, ReactionLowersTheClampingForce) {
  const SceneSpec s = load_scene(kRoot + "/host_sim/scenes/reaction-lwr.yaml");
  RunOptions o = quiet();
  o.record_trace = false;
  o.reaction = "none";
  const RunResult none = run_scene(s, o);
  o.reaction = "stop";
  const RunResult stop = run_scene(s, o);
  o.reaction = "gravity";
  const RunResult gravity = run_scene(s, o);
  ASSERT_EQ(none.score.events.size(), 1u);
  EXPECT_FALSE(none.reacted);
  ASSERT_TRUE(stop.reacted);
  EXPECT_GT(stop.reaction_time_s, none.score.events[0].start_s);
  EXPECT_LT(stop.reaction_time_s, none.score.events[0].start_s + 0.1);
  EXPECT_LT(stop.peak_contact_force_N, 0.6 * none.peak_contact_force_N);
  EXPECT_LT(gravity.peak_contact_force_N, 0.6 * none.peak_contact_force_N);
  // Under gravity compensation only, the arm is pushed off the chest at once.
  ASSERT_EQ(gravity.score.events.size(), 1u);
  EXPECT_LT(gravity.score.events[0].end_s - gravity.score.events[0].start_s, 0.5);
  EXPECT_GT(none.score.events[0].end_s - none.score.events[0].start_s, 3.0);
}

// The PUMA holding the 2.86 kg shaft (section 5.4.2): the detector runs the model that
// knows the shaft, so before any contact its residual on joint 2 stays far below the
// shaft's own gravity moment about that joint (which a model without it would show in
// full), and the faster of the two strikes is the harder one.
TEST(SceneRun, ShaftSceneRunsTheModelThatHoldsTheShaft) {
  const SceneSpec s = load_scene(kRoot + "/host_sim/scenes/ch5-puma-shaft.yaml");
  EXPECT_EQ(s.robot, "puma560_shaft");
  RunOptions o = quiet();
  const RunResult r = run_scene(s, o);
  ASSERT_EQ(r.score.events.size(), 2u);
  const double first_contact = r.score.events[0].start_s;
  // The shaft's COM is 0.33 m along the level link 6 axis, whose wrist centre is 0.74 m
  // from joint 2's axis in the scene's pose: its moment about joint 2 is m g (0.74 + 0.33).
  const double shaft_moment = 2.86 * 9.81 * (0.7366 + 0.33);
  double worst = 0;
  for (const TraceSample& x : r.trace.samples()) {
    if (x.t > 0.3 && x.t < first_contact) worst = std::max(worst, std::abs(static_cast<double>(x.r[1])));
  }
  EXPECT_LT(worst, 0.1 * shaft_moment);
  EXPECT_GT(worst, 0.0);  // the residual was traced at all
  EXPECT_EQ(r.score.events[0].kind, "strike");
  EXPECT_GT(r.score.events[1].peak_force_N, r.score.events[0].peak_force_N);
}

// A scene picks its detector by the robot's name from the build's registry (tauguard_robots.hpp); a robot
// with a description but no detector model is refused with the list that is built.
TEST(SceneRun, RobotWithoutADetectorIsRefusedNamingTheBuiltOnes) {
  // Every robot with a detector file in robots/, and the test arm that tests/robots/ adds
  // from the build tree: the registry is made from the files, not kept by hand.
  const std::string names = std::string(", ") + supported_robots() + ", ";
  int shipped = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kRoot + "/robots")) {
    const std::string file = entry.path().filename().string();
    const std::string suffix = "_detector.yaml";
    if (file.size() <= suffix.size() || file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string robot = file.substr(0, file.size() - suffix.size());
    EXPECT_NE(names.find(", " + robot + ", "), std::string::npos) << robot << " is not in: " << supported_robots();
    ++shipped;
  }
  EXPECT_GE(shipped, 4);
  EXPECT_NE(names.find(", test_arm2, "), std::string::npos) << supported_robots();
  EXPECT_EQ(names.find(", lwr4_zero_pattern, "), std::string::npos) << "a model without a detector file is no robot of the registry";
  std::ifstream in(kRoot + "/host_sim/scenes/ci-short-lwr.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string robot = "robot: ../../robots/lwr4.yaml\n";
  ASSERT_NE(text.find(robot), std::string::npos);
  text.replace(text.find(robot), robot.size(), "robot: ../../robots/lwr4_zero_pattern.yaml\n");
  const std::string path = tauguard::test::output_path("scene_run", "no_detector.yaml");
  tauguard::test::write_file(path, tauguard::test::scene_text_for_anywhere(text, kRoot + "/host_sim/scenes"));
  try {
    run_scene(load_scene(path), quiet());
    ADD_FAILURE() << "lwr4_zero_pattern has no detector binding";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'lwr4_zero_pattern'"), std::string::npos) << m;
    EXPECT_NE(m.find(std::string("supported: ") + supported_robots()), std::string::npos) << m;
  }
}

// detector.model (tauguard-sim --detector-model): the plant from the scene's robot, the
// detector from another generated model. On the true LWR (no model error), in the first 8
// collision-free seconds of the CI scene, the identified model's r_s is within the
// identification's few-hundredths of a newton metre of the true model's, and far closer
// to it than a 2 % error in every inertial parameter makes it.
TEST(SceneRun, DetectorModelRunsTheIdentifiedModelOnTheTruePlant) {
  SceneSpec s = load_scene(kRoot + "/host_sim/scenes/ci-short-lwr.yaml");
  RunOptions o = quiet();
  o.duration_s = 8.0;
  auto worst_gap = [&](const SceneSpec& a, const SceneSpec& b) {
    const RunResult ra = run_scene(a, o), rb = run_scene(b, o);
    EXPECT_EQ(ra.trace.samples().size(), rb.trace.samples().size());
    double worst = 0;
    for (std::size_t k = 0; k < std::min(ra.trace.samples().size(), rb.trace.samples().size()); ++k) {
      if (ra.trace.samples()[k].t < 0.3) continue;  // the observers' start
      for (int j = 0; j < 7; ++j) {
        worst = std::max(worst, std::abs(static_cast<double>(ra.trace.samples()[k].r_s[static_cast<std::size_t>(j)]) -
                                         rb.trace.samples()[k].r_s[static_cast<std::size_t>(j)]));
      }
    }
    return worst;
  };
  SceneSpec truth = s;
  truth.inertial_error = 0;
  truth.friction_error = 0;
  SceneSpec identified = truth;
  identified.robot = "lwr4_identified";
  SceneSpec erroneous = s;  // the scene's own 2 % model error, in the plant
  erroneous.friction_error = 0;
  const double identified_gap = worst_gap(truth, identified), error_gap = worst_gap(truth, erroneous);
  EXPECT_GT(identified_gap, 0.0);  // a different model ran
  EXPECT_LT(identified_gap, 0.05);  // 0.0053 N m when written
  EXPECT_LT(identified_gap, 0.1 * error_gap) << identified_gap << " vs " << error_gap;  // 0.58 N m
  std::printf("[          ] largest r_s difference to the true model: identified %.4f N m, 2 %% error %.4f N m\n",
              identified_gap, error_gap);
}

// Flexible joints (eq. 2.1) from the scene file: the CI scene with joint springs between
// motors and links still detects its push without a false alarm; a sub-step too long for
// the springs is refused with the count that would do.
TEST(SceneRun, FlexibleJointsFromTheSceneFile) {
  std::ifstream in(kRoot + "/host_sim/scenes/ci-short-lwr.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string rigid = "  motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]\n";
  ASSERT_NE(text.find(rigid), std::string::npos);
  text.replace(text.find(rigid), rigid.size(),
               "  flexible:\n"
               "    stiffness_Nm_per_rad: [10000, 10000, 5000, 5000, 2000, 2000, 2000]\n"
               "    damping_Nms_per_rad: [20, 20, 10, 10, 0.05, 0.05, 0.01]\n"
               "    motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]\n");
  const std::string path = tauguard::test::output_path("scene_run", "flexible.yaml");
  const auto write = [&](const std::string& t) {
    tauguard::test::write_file(path, tauguard::test::scene_text_for_anywhere(t, kRoot + "/host_sim/scenes"));
  };
  const std::string one_step = "  substeps: 1\n";
  ASSERT_NE(text.find(one_step), std::string::npos);
  write(text);
  try {
    run_scene(load_scene(path), quiet());
    ADD_FAILURE() << "one RK4 step per ms is too long for the joint springs";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("substeps >="), std::string::npos) << e.what();
  }
  text.replace(text.find(one_step), one_step.size(), "  substeps: 4\n");
  write(text);
  RunOptions o = quiet();
  o.record_trace = false;
  const RunResult r = run_scene(load_scene(path), o);
  ASSERT_EQ(r.score.events.size(), 1u);
  EXPECT_EQ(r.score.summary[1].detected, 1);  // constant band on r_s
  EXPECT_EQ(r.score.summary[1].false_alarms, 0);
  EXPECT_EQ(r.score.summary[0].false_alarms, 0);
}

// Every shipped scene and campaign loads, and every scene runs (briefly): a scene file that
// names a missing trajectory, an unknown preset or a collision the robot cannot have fails
// here, not in a user's hands.
TEST(SceneRun, EveryShippedSceneLoadsAndRuns) {
  int scenes = 0, campaigns = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kRoot + "/host_sim/scenes")) {
    const std::string path = entry.path().string();
    if (entry.path().extension() != ".yaml" || entry.path().filename().string()[0] == '.') continue;
    if (is_campaign_file(path)) {
      const CampaignSpec c = load_campaign(path);
      EXPECT_FALSE(campaign_runs(c).empty()) << path;
      ++campaigns;
      continue;
    }
    const SceneSpec s = load_scene(path);
    RunOptions o = quiet();
    o.duration_s = 0.3;
    o.record_trace = false;
    const RunResult r = run_scene(s, o);
    EXPECT_EQ(r.cycles, static_cast<std::uint64_t>(std::llround(0.3 / s.control_period_s))) << path;
    ++scenes;
  }
  EXPECT_GE(scenes, 10);  // ch3-lwr-1..3, ch4-lwr, ch5-lwr, ch5-puma, ch5-puma-shaft, ci-short-lwr, reaction, bench
  EXPECT_GE(campaigns, 1);
}

// A small campaign: its runs are drawn from the seed, scored as one, and the result does not
// depend on how many threads ran it.
TEST(SceneRun, CampaignIsTheSumOfItsRunsWhateverTheThreads) {
  const std::string path = tauguard::test::output_path("scene_run", "campaign.yaml");
  {
    std::ofstream f(path);
    f << "format: tauguard-campaign-1\nname: test-campaign\nscene: " + kRoot + "/host_sim/scenes/ci-short-lwr.yaml\nseed: 2\nruns: 2\n"
         "run_duration_s: 6\ncollisions_per_run: 2\ncollision_free_runs: 1\n"
         "motion: {joints: [1, 2], margin_deg: 40, speed_fraction: 0.3, min_segment_s: 2}\n"
         "collisions: {kinds: [ramp, impulse], links: [2, 4], peak_N: [20, 60], length_s: [0.2, 0.4], "
         "first_s: 2, spacing_s: 1.5}\n";
  }
  const CampaignSpec c = load_campaign(path);
  const auto runs = campaign_runs(c);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].scene.collisions.size(), 2u);
  EXPECT_EQ(runs[2].scene.collisions.size(), 0u);  // the collision-free run
  EXPECT_EQ(runs[0].scene.model_seed, runs[1].scene.model_seed);  // one robot
  EXPECT_NE(runs[0].scene.seed, runs[1].scene.seed);             // its own noise per run
  for (const auto& r : runs) {
    for (const auto& k : r.scene.collisions) {
      EXPECT_GE(k.peak_N, 20.0);
      EXPECT_LE(k.peak_N, 60.0);
      EXPECT_GE(k.start_s, 2.0);
      EXPECT_TRUE(k.link == 2 || k.link == 4);
    }
  }
  const CampaignResult one = run_campaign(c, quiet(), 1, {});
  const CampaignResult two = run_campaign(c, quiet(), 2, {});
  EXPECT_NEAR(one.simulated_s, 18.0, 1e-9);
  ASSERT_EQ(one.score.events.size(), two.score.events.size());
  int events = 0, false_alarms = 0;
  for (const auto& r : one.runs) {
    events += static_cast<int>(r.events.size());
    false_alarms += r.summary[0].false_alarms;
  }
  EXPECT_EQ(static_cast<int>(one.score.events.size()), events);
  EXPECT_EQ(one.score.summary[0].false_alarms, false_alarms);
  for (int col = 0; col < kScoredColumns; ++col) {
    EXPECT_EQ(one.score.summary[col].detected, two.score.summary[col].detected) << column_name(col);
    EXPECT_EQ(one.score.summary[col].false_alarms, two.score.summary[col].false_alarms) << column_name(col);
    EXPECT_EQ(one.score.summary[col].delay_median_s, two.score.summary[col].delay_median_s) << column_name(col);
  }
  // One run alone (tauguard-sim --run) is that run of the campaign: the same collisions, the
  // same detections and delays, and the same false alarms; with its trace.
  for (int k : {2, 3}) {
    RunOptions o = quiet();
    o.record_trace = true;
    const RunResult alone = run_campaign_run(c, k, o);
    const ScoreResult& in_campaign = one.runs[static_cast<std::size_t>(k - 1)];
    ASSERT_EQ(alone.score.events.size(), in_campaign.events.size()) << "run " << k;
    EXPECT_FALSE(alone.trace.samples().empty()) << "run " << k;
    for (int col = 0; col < kScoredColumns; ++col) {
      EXPECT_EQ(alone.score.summary[col].false_alarms, in_campaign.summary[col].false_alarms) << column_name(col);
      for (std::size_t e = 0; e < in_campaign.events.size(); ++e) {
        EXPECT_EQ(alone.score.events[e].start_s, in_campaign.events[e].start_s);
        EXPECT_EQ(alone.score.results[col][e].detected, in_campaign.results[col][e].detected) << column_name(col);
        EXPECT_EQ(alone.score.results[col][e].delay_s, in_campaign.results[col][e].delay_s) << column_name(col);
      }
    }
  }
  EXPECT_EQ(one.runs[1].events.size(), 2u);  // run 2 has collisions, so the loop compared some
  for (int k : {0, 4}) {
    try {
      run_campaign_run(c, k, quiet());
      ADD_FAILURE() << "run " << k << " accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("no run " + std::to_string(k) + ": the campaign has runs 1..3 (2 with "
                                           "collisions, then 1 collision-free)"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace tauguard::sim

namespace tauguard::sim {
namespace {

// The detector tap (run_scene.hpp) sees the quantised Config once and every cycle's Input
// and Output, in order; a tap of another joint count or arithmetic is refused.
struct CountingTap final : DetectorTap<detector::FixedArith, 7> {
  void configured(const detector::Config<detector::FixedArith, 7>& c) override {
    ++configs;
    sample_time_inverse_raw = c.inv_sample_time.raw;
  }
  void cycle(const detector::Input<detector::FixedArith, 7>& in, const detector::Output<detector::FixedArith, 7>& out) override {
    if (in.sequence != cycles + 1 || out.cycle != cycles + 1) ++out_of_order;
    if (out.collision_now) ++collision_cycles;
    ++cycles;
  }
  int configs = 0;
  std::int64_t sample_time_inverse_raw = 0;
  std::uint32_t cycles = 0, out_of_order = 0, collision_cycles = 0;
};

struct WrongTap final : DetectorTap<detector::FixedArith, 6> {
  void configured(const detector::Config<detector::FixedArith, 6>&) override {}
  void cycle(const detector::Input<detector::FixedArith, 6>&, const detector::Output<detector::FixedArith, 6>&) override {}
};

TEST(SceneRun, DetectorTapSeesTheConfigAndEveryCycle) {
  const SceneSpec s = load_scene(std::string(TAUGUARD_SOURCE_DIR) + "/host_sim/scenes/ci-short-lwr.yaml");
  RunOptions o;
  o.progress = false;
  o.record_trace = false;
  CountingTap tap;
  o.detector_tap = &tap;
  const RunResult r = run_scene(s, o);
  EXPECT_EQ(tap.configs, 1);
  EXPECT_NE(tap.sample_time_inverse_raw, 0);
  EXPECT_EQ(tap.cycles, r.cycles);
  EXPECT_EQ(tap.out_of_order, 0u);
  EXPECT_GT(tap.collision_cycles, 0u);  // the scene's push
  WrongTap wrong;
  o.detector_tap = &wrong;
  EXPECT_THROW(run_scene(s, o), std::runtime_error);
  o.detector_tap = &tap;
  o.fixed_point = false;  // the double twin: a fixed-point tap does not fit
  EXPECT_THROW(run_scene(s, o), std::runtime_error);
}

}  // namespace
}  // namespace tauguard::sim
