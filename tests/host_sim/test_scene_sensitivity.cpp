// The sensitivity analysis (host_sim/scene/sensitivity.hpp) on hand-made scores whose T95,
// bins and delays are known, and the campaign fields the study needs (robot_seed, a
// collision-free campaign, logs of the collision-free runs).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/test_files.hpp"
#include "tauguard/host_sim/scene/campaign.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"
#include "tauguard/host_sim/scene/sensitivity.hpp"

namespace tauguard::sim {
namespace {

constexpr int kConstant = 0, kTimeVariant = 5;

// A score with one event per torque; detected(column, torque) decides each result, and the
// delay of a detection is torque milliseconds (so medians are known).
template <class F>
ScoreResult make_score(const std::vector<double>& torques, F detected, int constant_false_alarms = 0,
                       int tv_false_alarms = 0) {
  ScoreResult s;
  s.duration_s = 4000;
  s.collision_free_s = 3600;
  for (std::size_t i = 0; i < torques.size(); ++i) {
    CollisionEvent e;
    e.index = static_cast<int>(i) + 1;
    e.link = 2;
    e.peak_joint_torque_Nm = torques[i];
    s.events.push_back(e);
  }
  for (int c : {kConstant, kTimeVariant, kCombinedColumn}) {
    s.summary[static_cast<std::size_t>(c)].enabled = true;
    for (double t : torques) {
      EventResult r;
      r.detected = detected(c, t);
      r.delay_s = r.detected ? t * 1e-3 : 0;
      s.results[static_cast<std::size_t>(c)].push_back(r);
    }
  }
  s.summary[kConstant].false_alarms = constant_false_alarms;
  s.summary[kTimeVariant].false_alarms = tv_false_alarms;
  return s;
}

std::vector<double> one_to(int n) {
  std::vector<double> v;
  for (int i = 1; i <= n; ++i) v.push_back(i);
  return v;
}

const FamilySensitivity& family(const SensitivityResult& r, const char* name) {
  const FamilySensitivity* f = find_family(r, name);
  if (f == nullptr) throw std::runtime_error(std::string("no family ") + name);
  return *f;
}

// 40 collisions of 1..40 N m, the constant family finds those >= 10: 31 found. The tail at
// T holds 41 - T collisions; 31 / (41 - T) >= 0.95 first fails at T = 8 (31 of 33), so T95
// is 9 (31 of 32, one miss allowed in the tail). The time-variant family finds >= 4: T95 = 3
// (37 of 38).
TEST(Sensitivity, TailRuleOnKnownDetections) {
  const ScoreResult s = make_score(one_to(40), [](int c, double t) { return c == kConstant ? t >= 10 : t >= 4; });
  const SensitivityResult r = analyse_sensitivity(s, {});
  const FamilySensitivity& k = family(r, "constant");
  ASSERT_TRUE(k.t95_Nm.has_value());
  EXPECT_DOUBLE_EQ(*k.t95_Nm, 9);
  EXPECT_EQ(k.tail_collisions, 32);
  EXPECT_EQ(k.tail_detected, 31);
  EXPECT_EQ(k.detected, 31);
  EXPECT_EQ(k.collisions, 40);
  // Median delay of the detected at or above 9: 10..40 ms, 25 ms.
  ASSERT_TRUE(k.median_delay_tail_s.has_value());
  EXPECT_NEAR(*k.median_delay_tail_s, 0.025, 1e-12);
  const FamilySensitivity& tv = family(r, "time_variant");
  ASSERT_TRUE(tv.t95_Nm.has_value());
  EXPECT_DOUBLE_EQ(*tv.t95_Nm, 3);
  EXPECT_EQ(tv.tail_detected, 37);
  const std::string md = sensitivity_markdown({"x", "x.yaml", "lwr4", 1, "fixed"}, r);
  EXPECT_NE(md.find("Best: time_variant, T95 = 3.00 N m against 9.00 N m: ratio 0.33, met"), std::string::npos) << md;
}

// Another target rate: T80 of the same detections is 3 (31 of 38 = 0.816; 31 of 39 = 0.795).
// Misses while the family was in alarm at the contact's start are counted, and T95 over the
// collisions it met settled leaves them out: 40 collisions of 1..40 N m, the constant family
// finds those >= 10 except 25 and 30, at whose start it was in alarm (and 35, detected by
// a later episode in its window). Over all 40 no tail of 20 or more reaches 95 % (from 21 up:
// 18 of 20); over the 37 settled ones T95 = 9 (28 of 29 at or above it).
TEST(Sensitivity, MissesInAlarmAndT95OverSettledCollisions) {
  ScoreResult s = make_score(one_to(40), [](int, double t) { return t >= 10 && t != 25 && t != 30; });
  s.results[kConstant][24].in_alarm_at_start = true;  // torque 25
  s.results[kConstant][29].in_alarm_at_start = true;  // torque 30
  s.results[kConstant][34].in_alarm_at_start = true;  // torque 35, detected later in its window
  const SensitivityResult r = analyse_sensitivity(s, SensitivityOptions{});
  const FamilySensitivity& k = family(r, "constant");
  EXPECT_EQ(k.missed_in_alarm, 2);
  EXPECT_EQ(k.settled_collisions, 37);
  ASSERT_TRUE(k.t95_settled_Nm.has_value());
  EXPECT_EQ(*k.t95_settled_Nm, 9);
  EXPECT_EQ(k.settled_tail_collisions, 29);
  EXPECT_EQ(k.settled_tail_detected, 28);
  EXPECT_FALSE(k.t95_ignoring_false_alarms_Nm.has_value());
  const FamilySensitivity& tv = family(r, "time_variant");
  EXPECT_EQ(tv.missed_in_alarm, 0);
  EXPECT_EQ(tv.settled_collisions, 40);
  EXPECT_EQ(tv.t95_settled_Nm, tv.t95_ignoring_false_alarms_Nm);
  const std::string md = sensitivity_markdown(ReportHeader{"c", "c.yaml", "lwr4", 1, "double"}, r);
  EXPECT_NE(md.find("constant 2 of 11, T95 9.00 N m (28 of 29 of 37 settled)"), std::string::npos) << md;
  EXPECT_NE(sensitivity_csv(r).find(",2,37,9\n"), std::string::npos) << sensitivity_csv(r);
}

TEST(Sensitivity, OtherTargetRate) {
  const ScoreResult s = make_score(one_to(40), [](int, double t) { return t >= 10; });
  SensitivityOptions o;
  o.target_rate = 0.8;
  const SensitivityResult r = analyse_sensitivity(s, o);
  EXPECT_DOUBLE_EQ(*family(r, "constant").t95_Nm, 3);
  EXPECT_NE(sensitivity_markdown({"x", "x.yaml", "lwr4", 1, "fixed"}, r).find("| T80 (N m) |"), std::string::npos);
  EXPECT_NE(sensitivity_csv(r).find("constant,all,all,40,31,0.775000,0.025000,0,0,0.8,3,3,38,31,"), std::string::npos)
      << sensitivity_csv(r);
}

TEST(Sensitivity, GoalNotMetWhenTheBestIsMoreThanHalf) {
  const ScoreResult s = make_score(one_to(40), [](int c, double t) { return c == kConstant ? t >= 10 : t >= 7; });
  const SensitivityResult r = analyse_sensitivity(s, {});
  EXPECT_DOUBLE_EQ(*family(r, "time_variant").t95_Nm, 6);  // 34 of 35
  const std::string md = sensitivity_markdown({"x", "x.yaml", "lwr4", 1, "fixed"}, r);
  EXPECT_NE(md.find("ratio 0.67, not met"), std::string::npos) << md;
}

// A single false alarm anywhere takes the family's T95 away; what it would have been is
// still reported, and the goal cannot be judged without the constant's.
TEST(Sensitivity, FalseAlarmsMakeT95NotApplicable) {
  const ScoreResult s = make_score(one_to(40), [](int c, double t) { return c == kConstant ? t >= 10 : t >= 4; }, 1, 0);
  const SensitivityResult r = analyse_sensitivity(s, {});
  const FamilySensitivity& k = family(r, "constant");
  EXPECT_FALSE(k.t95_Nm.has_value());
  ASSERT_TRUE(k.t95_ignoring_false_alarms_Nm.has_value());
  EXPECT_DOUBLE_EQ(*k.t95_ignoring_false_alarms_Nm, 9);
  EXPECT_TRUE(family(r, "time_variant").t95_Nm.has_value());
  const std::string md = sensitivity_markdown({"x", "x.yaml", "lwr4", 1, "fixed"}, r);
  EXPECT_NE(md.find("n/a (false alarms)"), std::string::npos) << md;
  EXPECT_NE(md.find("Cannot be judged: the constant family has no T95 at zero false alarms"), std::string::npos) << md;
}

// Given the collision-free runs, only their false alarms decide; those of the runs with
// collisions are reported beside.
TEST(Sensitivity, CollisionFreeRunsDecideTheFalseAlarmRule) {
  const ScoreResult s = make_score(one_to(40), [](int, double t) { return t >= 10; }, 3, 2);
  ScoreResult free;
  free.duration_s = 3600;
  free.summary[kConstant].false_alarms = 0;
  free.summary[kTimeVariant].false_alarms = 2;
  free.summary[kTimeVariant].false_alarm_joints = {0, 0, 0, 0, 1, 0, 2, 0};  // one crossed two joints
  const SensitivityResult r = analyse_sensitivity(s, {}, &free);
  const FamilySensitivity& k = family(r, "constant");
  EXPECT_TRUE(k.t95_Nm.has_value());
  EXPECT_EQ(k.false_alarms_collision_free, 0);
  EXPECT_EQ(k.false_alarms_with_collisions, 3);
  const FamilySensitivity& tv = family(r, "time_variant");
  EXPECT_FALSE(tv.t95_Nm.has_value());
  EXPECT_EQ(tv.false_alarms_collision_free, 2);
  EXPECT_EQ(tv.false_alarms_with_collisions, 0);
  // Where they were, in the table's text.
  EXPECT_EQ(tv.false_alarm_joints_collision_free[6], 2);
  const std::string md = sensitivity_markdown({"x", "x.yaml", "lwr4", 1, "fixed"}, r);
  EXPECT_NE(md.find("by joint (a false alarm counts on every joint crossing in the cycle that makes it one): "
                    "time_variant: joint 5 1, joint 7 2;"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("constant: joint"), std::string::npos) << md;  // none of its own
  // Without them every false alarm counts.
  EXPECT_FALSE(family(analyse_sensitivity(s, {}), "constant").t95_Nm.has_value());
  // Collision-free runs with collisions are a caller's mistake.
  EXPECT_THROW(analyse_sensitivity(s, {}, &s), std::invalid_argument);
}

TEST(Sensitivity, EveryCollisionMissed) {
  const ScoreResult s = make_score(one_to(40), [](int, double) { return false; });
  const SensitivityResult r = analyse_sensitivity(s, {});
  for (const FamilySensitivity& f : r.families) {
    EXPECT_FALSE(f.t95_Nm.has_value());
    EXPECT_FALSE(f.t95_ignoring_false_alarms_Nm.has_value());
    EXPECT_FALSE(f.median_delay_s.has_value());
    EXPECT_EQ(f.detected, 0);
    for (const SensitivityBin& b : f.bins) {
      ASSERT_TRUE(b.rate.has_value());
      EXPECT_EQ(*b.rate, 0);
      EXPECT_FALSE(b.median_delay_s.has_value());
    }
  }
  const std::string md = sensitivity_markdown({"x", "x.yaml", "lwr4", 1, "fixed"}, r);
  EXPECT_NE(md.find("not reached"), std::string::npos);
  EXPECT_NE(md.find("Cannot be judged"), std::string::npos);
}

// Bins are [lo, hi): 2 N m belongs to 2-4; the open bins appear only when they hold
// collisions; a bin without collisions has no rate.
TEST(Sensitivity, BinsEdgesEmptyAndOpen) {
  const std::vector<double> torques = {0.5, 1, 1.5, 2, 9, 12, 15.99, 16, 45};
  const ScoreResult s = make_score(torques, [](int, double t) { return t >= 9; });
  SensitivityOptions o;
  o.min_tail_count = 1;
  const SensitivityResult r = analyse_sensitivity(s, o);
  const FamilySensitivity& k = family(r, "constant");
  // below 1, 1-2, 2-4, 4-8, 8-16, 16-30, >= 30
  ASSERT_EQ(k.bins.size(), 7u);
  EXPECT_FALSE(k.bins[0].lo_Nm.has_value());
  EXPECT_EQ(k.bins[0].collisions, 1);
  EXPECT_EQ(k.bins[1].collisions, 2);  // 1, 1.5
  EXPECT_EQ(k.bins[2].collisions, 1);  // 2
  EXPECT_EQ(k.bins[3].collisions, 0);  // 4-8: none
  EXPECT_FALSE(k.bins[3].rate.has_value());
  EXPECT_EQ(k.bins[4].collisions, 3);  // 9, 12, 15.99
  EXPECT_EQ(k.bins[4].detected, 3);
  ASSERT_TRUE(k.bins[4].median_delay_s.has_value());
  EXPECT_NEAR(*k.bins[4].median_delay_s, 0.012, 1e-12);
  EXPECT_EQ(k.bins[5].collisions, 1);  // 16
  EXPECT_FALSE(k.bins[6].hi_Nm.has_value());
  EXPECT_EQ(k.bins[6].collisions, 1);  // 45
  // Five found at 9 and above, nothing below: T95 = 9 with min tail 1.
  EXPECT_DOUBLE_EQ(*k.t95_Nm, 9);
  const std::string md = sensitivity_markdown({"x", "x.yaml", "lwr4", 1, "fixed"}, r);
  EXPECT_NE(md.find("no collision"), std::string::npos) << md;
  EXPECT_NE(md.find("| < 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| >= 30 |"), std::string::npos) << md;

  // Without collisions outside the edges the open bins are not listed.
  const ScoreResult inside = make_score({1.5, 3, 20}, [](int, double) { return true; });
  EXPECT_EQ(family(analyse_sensitivity(inside, o), "constant").bins.size(), 5u);
}

// The largest few collisions alone cannot make a T95: the tail needs min_tail_count.
TEST(Sensitivity, MinimumTailCount) {
  const ScoreResult s = make_score(one_to(40), [](int, double t) { return t >= 36; });
  EXPECT_FALSE(family(analyse_sensitivity(s, {}), "constant").t95_ignoring_false_alarms_Nm.has_value());
  SensitivityOptions o;
  o.min_tail_count = 5;
  EXPECT_DOUBLE_EQ(*family(analyse_sensitivity(s, o), "constant").t95_Nm, 36);
}

// 19 of 20 is exactly 95 %, with ties entering together.
TEST(Sensitivity, ExactlyTheTargetRateWithTies) {
  std::vector<double> torques(20, 5.0);
  int k = 0;
  const ScoreResult s = make_score(torques, [&](int, double) { return (k++ % 20) != 0; });
  const SensitivityResult r = analyse_sensitivity(s, {});  // f refers into it
  const FamilySensitivity& f = family(r, "constant");
  ASSERT_TRUE(f.t95_Nm.has_value());
  EXPECT_DOUBLE_EQ(*f.t95_Nm, 5);
  EXPECT_EQ(f.tail_collisions, 20);
  EXPECT_EQ(f.tail_detected, 19);
}

TEST(Sensitivity, OnlyEnabledColumnsAndCsvRows) {
  const ScoreResult s = make_score(one_to(40), [](int, double t) { return t >= 10; });
  const SensitivityResult r = analyse_sensitivity(s, {});
  ASSERT_EQ(r.families.size(), 3u);
  EXPECT_EQ(find_family(r, "velocity"), nullptr);
  EXPECT_NE(find_family(r, "decision"), nullptr);
  const std::string csv = sensitivity_csv(r);
  int lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 1 + 3 * (1 + 6));  // header, per family "all", the five bins and ">= 30" (30..40)
  EXPECT_NE(csv.find("constant,all,all,40,31,"), std::string::npos) << csv;
}

TEST(Sensitivity, BadOptionsRejected) {
  const ScoreResult s = make_score(one_to(4), [](int, double) { return true; });
  SensitivityOptions o;
  o.bin_edges_Nm = {1, 4, 2};
  EXPECT_THROW(analyse_sensitivity(s, o), std::invalid_argument);
  o.bin_edges_Nm = {0, 1};
  EXPECT_THROW(analyse_sensitivity(s, o), std::invalid_argument);
  o.bin_edges_Nm = {1};
  EXPECT_THROW(analyse_sensitivity(s, o), std::invalid_argument);
  o = {};
  o.target_rate = 0;
  EXPECT_THROW(analyse_sensitivity(s, o), std::invalid_argument);
  o = {};
  o.min_tail_count = 0;
  EXPECT_THROW(analyse_sensitivity(s, o), std::invalid_argument);
  ScoreResult broken = s;
  broken.results[kConstant].pop_back();
  EXPECT_THROW(analyse_sensitivity(broken, {}), std::invalid_argument);
}

// The campaign fields of the study: robot_seed keeps the model error across seeds, a
// campaign may be collision-free, and one with nothing to run names the field.
const std::string kRoot = TAUGUARD_SOURCE_DIR;

std::string write_campaign(const std::string& name, const std::string& body) {
  const std::filesystem::path dir = std::filesystem::path(tauguard::test::output_dir("scene_sensitivity"));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream f(path);
  f << "format: tauguard-campaign-1\nname: " << name << "\nscene: " << kRoot
    << "/host_sim/scenes/ci-short-lwr.yaml\n" << body
    << "motion: {joints: [1, 2], min_segment_s: 1.5}\ncollisions: {links: [2, 4], peak_N: [5, 50], length_s: [0.1, 0.2], "
       "first_s: 1, spacing_s: 2}\n";
  return path;
}

TEST(SensitivityCampaign, RobotSeedKeepsTheModelError) {
  const std::string path = write_campaign("robot-seed.yaml", "seed: 7\nrobot_seed: 3\nruns: 1\nrun_duration_s: 5\n"
                                                             "collisions_per_run: 1\ncollision_free_runs: 1\n");
  CampaignSpec c = load_campaign(path);
  ASSERT_TRUE(c.robot_seed.has_value());
  for (const CampaignRun& r : campaign_runs(c)) EXPECT_EQ(r.scene.model_seed, 3u);
  c.seed = 8;
  for (const CampaignRun& r : campaign_runs(c)) EXPECT_EQ(r.scene.model_seed, 3u);
  c.robot_seed.reset();
  for (const CampaignRun& r : campaign_runs(c)) EXPECT_EQ(r.scene.model_seed, 8u);
}

TEST(SensitivityCampaign, CollisionFreeCampaignAndNothingToRun) {
  const CampaignSpec free = load_campaign(write_campaign(
      "free.yaml", "seed: 1\nruns: 0\nrun_duration_s: 5\ncollisions_per_run: 0\ncollision_free_runs: 2\n"));
  const auto runs = campaign_runs(free);
  ASSERT_EQ(runs.size(), 2u);
  for (const CampaignRun& r : runs) EXPECT_TRUE(r.scene.collisions.empty());
  const std::string none = write_campaign("none.yaml", "seed: 1\nruns: 0\nrun_duration_s: 5\ncollisions_per_run: 0\n");
  try {
    load_campaign(none);
    FAIL() << "a campaign with nothing to run loaded";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("runs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("none.yaml"), std::string::npos) << e.what();
  }
}

// Only the collision-free runs write logs, named after the run.
TEST(SensitivityCampaign, LogsOfTheCollisionFreeRuns) {
  const CampaignSpec c = load_campaign(write_campaign(
      "logs.yaml", "seed: 1\nruns: 1\nrun_duration_s: 3\ncollisions_per_run: 1\ncollision_free_runs: 1\n"));
  const std::filesystem::path dir = std::filesystem::path(tauguard::test::output_dir("scene_sensitivity")) / "logs";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  RunOptions o;
  o.progress = false;
  o.record_trace = false;
  const CampaignResult r = run_campaign(c, o, 2, {}, dir.string());
  EXPECT_EQ(r.runs.size(), 2u);
  const auto runs = campaign_runs(c);
  EXPECT_FALSE(std::filesystem::exists(free_run_log_path(dir.string(), runs[0])));
  ASSERT_TRUE(std::filesystem::exists(free_run_log_path(dir.string(), runs[1])));
  std::ifstream f(free_run_log_path(dir.string(), runs[1]));
  std::string first;
  std::getline(f, first);
  EXPECT_EQ(first, "# tauguard-log-1");
}

}  // namespace
}  // namespace tauguard::sim
