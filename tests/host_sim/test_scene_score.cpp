// The scorer (host_sim/scene/score.hpp) on hand-made crossing patterns whose detections,
// delays, false alarms and isolation are known.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "tauguard/host_sim/scene/score.hpp"

namespace tauguard::sim {
namespace {

constexpr double kT = 0.001;
constexpr std::uint8_t kConst = 1u << 0;  // Family::kConstant
constexpr std::uint8_t kTv = 1u << 5;     // Family::kTimeVariant

// Runs `cycles` cycles of 3 joints; crossing(k, crossed) fills each cycle's masks.
template <class F>
ScoreResult run(int cycles, F crossing, std::vector<CollisionEvent> events, double grace = 0.1) {
  Scorer s(3, kT, grace, kConst | kTv);
  for (int k = 0; k < cycles; ++k) {
    std::uint8_t crossed[3] = {0, 0, 0};
    crossing(k, crossed);
    const bool any = (crossed[0] | crossed[1] | crossed[2]) != 0;
    int distal = -1;
    for (int j = 0; j < 3; ++j) {
      if (crossed[j]) distal = j;
    }
    s.cycle(k * kT, crossed, any, distal);
  }
  return s.finish(std::move(events));
}

CollisionEvent event(int index, int link, double start, double end) {
  CollisionEvent e;
  e.index = index;
  e.link = link;
  e.start_s = start;
  e.end_s = end;
  return e;
}

TEST(SceneScore, DetectionDelayIsFromContactStartToFirstCrossing) {
  // Contact on link 2 over [1.0, 1.2] s; the constant family crosses on joint 1 from 1.050 s
  // and on joint 2 from 1.080 s to 1.150 s; the time-variant family never.
  const auto r = run(3000, [](int k, std::uint8_t* c) {
    if (k >= 1050 && k < 1150) c[0] |= kConst;
    if (k >= 1080 && k < 1150) c[1] |= kConst;
  }, {event(1, 2, 1.0, 1.2)});
  const auto& sc = r.summary[0];
  EXPECT_EQ(sc.detected, 1);
  EXPECT_EQ(sc.missed, 0);
  EXPECT_EQ(sc.false_alarms, 0);
  ASSERT_TRUE(sc.delay_median_s.has_value());
  EXPECT_NEAR(*sc.delay_median_s, 0.050, 1e-9);
  // The most distal joint crossing within the window is joint 2: the struck link.
  EXPECT_EQ(r.results[0][0].candidate_joint, 2);
  EXPECT_EQ(sc.isolated, 1);
  EXPECT_EQ(r.summary[5].detected, 0);
  EXPECT_EQ(r.summary[5].missed, 1);
  EXPECT_FALSE(r.summary[5].delay_min_s.has_value());
  // Families not enabled are not reported.
  EXPECT_FALSE(r.summary[2].enabled);
  EXPECT_TRUE(r.summary[kCombinedColumn].enabled);
  EXPECT_EQ(r.summary[kCombinedColumn].detected, 1);
}

TEST(SceneScore, FalseAlarmsCountEpisodesOutsideWindowsPerHourOfCollisionFreeTime) {
  // Two episodes outside any window (one cycle, then 100 cycles), one inside the window's
  // grace time (not a false alarm), and an episode that starts inside the window and runs
  // past its end (the detection, and a false alarm once it outlasts the window).
  const auto r = run(10000, [](int k, std::uint8_t* c) {
    if (k == 500) c[0] |= kTv;
    if (k >= 2000 && k < 2100) c[2] |= kTv;
    if (k >= 5150 && k < 5160) c[1] |= kTv;  // grace: window is [5.0, 5.1 + 0.1]
    if (k >= 8050 && k < 8500) c[0] |= kTv;  // starts in [8.0, 8.1 + 0.1], ends at 8.5 s
  }, {event(1, 1, 5.0, 5.1), event(2, 1, 8.0, 8.1)});
  const auto& tv = r.summary[5];
  EXPECT_EQ(tv.false_alarms, 3);
  // Event 1's crossing is in its grace time, which counts as its detection.
  EXPECT_EQ(tv.detected, 2);
  EXPECT_NEAR(r.results[5][0].delay_s, 0.150, 1e-9);
  EXPECT_NEAR(r.duration_s, 10.0, 1e-12);
  EXPECT_NEAR(r.collision_free_s, 10.0 - 2 * 0.2, 1e-9);
  EXPECT_NEAR(tv.false_alarms_per_hour, 3 * 3600.0 / r.collision_free_s, 1e-9);
  EXPECT_EQ(r.summary[0].false_alarms, 0);
  // Their joints: 1, 3, and 1 again (the episode that outlasts its window, in its first
  // cycle past it); the decision's are its candidate joints, the same here.
  const std::array<int, kMaxScoredJoints> joints = {2, 0, 1, 0, 0, 0, 0, 0};
  EXPECT_EQ(tv.false_alarm_joints, joints);
  EXPECT_EQ(r.summary[kCombinedColumn].false_alarm_joints, joints);
  EXPECT_EQ(r.summary[0].false_alarm_joints, (std::array<int, kMaxScoredJoints>{}));
}

// A false alarm counts on every joint crossing in the cycle that makes it one (not on a
// joint that joins the episode later), and merged runs add them up.
TEST(SceneScore, FalseAlarmJointsAreThoseCrossingWhenItBecomesOne) {
  const auto crossing = [](int k, std::uint8_t* c) {
    if (k >= 100 && k < 200) c[1] |= kConst;
    if (k >= 100 && k < 200) c[2] |= kConst;
    if (k >= 150 && k < 200) c[0] |= kConst;  // joins the episode later
  };
  const auto r = run(1000, crossing, {});
  EXPECT_EQ(r.summary[0].false_alarms, 1);
  EXPECT_EQ(r.summary[0].false_alarm_joints, (std::array<int, kMaxScoredJoints>{0, 1, 1, 0, 0, 0, 0, 0}));
  EXPECT_EQ(r.summary[kCombinedColumn].false_alarm_joints, (std::array<int, kMaxScoredJoints>{0, 0, 1, 0, 0, 0, 0, 0}));
  const auto merged = merge_scores({r, r, r});
  EXPECT_EQ(merged.summary[0].false_alarms, 3);
  EXPECT_EQ(merged.summary[0].false_alarm_joints, (std::array<int, kMaxScoredJoints>{0, 3, 3, 0, 0, 0, 0, 0}));
}

// A family already in alarm when a contact starts has not detected it: the alarm began
// outside every window (one false alarm), and it continues through the window.
TEST(SceneScore, AnAlarmRunningBeforeTheContactDetectsNothing) {
  const auto r = run(3000, [](int k, std::uint8_t* c) {
    if (k >= 900 && k < 1500) c[0] |= kConst;
  }, {event(1, 1, 1.0, 1.1)});
  EXPECT_EQ(r.summary[0].detected, 0);
  EXPECT_EQ(r.summary[0].false_alarms, 1);
  // ... and the miss is marked as one while in alarm; the time-variant family, silent, missed
  // it without being in alarm.
  EXPECT_TRUE(r.results[0][0].in_alarm_at_start);
  EXPECT_EQ(r.summary[0].missed_in_alarm, 1);
  EXPECT_FALSE(r.results[5][0].in_alarm_at_start);
  EXPECT_EQ(r.summary[5].missed, 1);
  EXPECT_EQ(r.summary[5].missed_in_alarm, 0);
}

// An alarm that ends inside the window and a new episode that begins in it: the contact is
// detected by the second (delay from the contact's start), and the first is still recorded.
// An alarm that ends before the window opens leaves the next contact settled.
TEST(SceneScore, AnAlarmEndingInTheWindowLetsANewEpisodeDetect) {
  const auto r = run(6000, [](int k, std::uint8_t* c) {
    if (k >= 900 && k < 1030) c[0] |= kConst;   // running when contact 1 starts at 1.0 s
    if (k >= 1060 && k < 1090) c[0] |= kConst;  // a new episode in contact 1's window
    if (k >= 2500 && k < 2990) c[0] |= kConst;  // ends 10 ms before contact 2
  }, {event(1, 1, 1.0, 1.1), event(2, 1, 3.0, 3.1)});
  EXPECT_TRUE(r.results[0][0].in_alarm_at_start);
  EXPECT_TRUE(r.results[0][0].detected);
  EXPECT_NEAR(r.results[0][0].delay_s, 0.060, 1e-9);
  EXPECT_FALSE(r.results[0][1].in_alarm_at_start);
  EXPECT_FALSE(r.results[0][1].detected);
  EXPECT_EQ(r.summary[0].missed, 1);
  EXPECT_EQ(r.summary[0].missed_in_alarm, 0);
  const auto merged = merge_scores({r, r});
  EXPECT_TRUE(merged.results[0][2].in_alarm_at_start);
  EXPECT_EQ(merged.summary[0].missed_in_alarm, 0);
  EXPECT_EQ(merged.summary[0].missed, 2);
}

TEST(SceneScore, MedianOfAnEvenNumberOfDelaysIsTheMeanOfTheMiddleTwo) {
  const auto r = run(4000, [](int k, std::uint8_t* c) {
    if (k == 1010 || k == 2030 || k == 3040) c[0] |= kConst;
    if (k == 500 + 10) c[0] |= kConst;
  }, {event(1, 1, 0.5, 0.6), event(2, 1, 1.0, 1.1), event(3, 1, 2.0, 2.1), event(4, 1, 3.0, 3.1)});
  const auto& sc = r.summary[0];
  EXPECT_EQ(sc.detected, 4);
  EXPECT_NEAR(*sc.delay_min_s, 0.010, 1e-9);
  EXPECT_NEAR(*sc.delay_max_s, 0.040, 1e-9);
  EXPECT_NEAR(*sc.delay_median_s, 0.020, 1e-9);  // (0.010, 0.010, 0.030, 0.040)
}

TEST(SceneScore, OverlappingWindowsAreCountedOnceInTheCollisionFreeTime) {
  const auto r = run(5000, [](int, std::uint8_t*) {}, {event(1, 1, 1.0, 1.5), event(2, 1, 1.2, 2.0)});
  EXPECT_NEAR(r.collision_free_s, 5.0 - (2.1 - 1.0), 1e-9);
  EXPECT_EQ(r.summary[0].missed, 2);
}

// A family that does not watch the struck link's joint isolates right when it names the
// most distal joint it watches before that link.
TEST(SceneScore, IsolationCountsOnlyWatchedJoints) {
  Scorer s(3, kT, 0.1, kConst);
  s.watch(0, 0b101);  // joints 1 and 3
  for (int k = 0; k < 2000; ++k) {
    std::uint8_t crossed[3] = {0, 0, 0};
    if (k >= 1010 && k < 1100) crossed[0] = kConst;  // joint 1 (joint 3 beyond link 2: never)
    s.cycle(k * kT, crossed, crossed[0] != 0, crossed[0] ? 0 : -1);
  }
  const auto r = s.finish({event(1, 2, 1.0, 1.1)});
  EXPECT_EQ(r.results[0][0].expected_joint, 1);
  EXPECT_EQ(r.results[0][0].candidate_joint, 1);
  EXPECT_EQ(r.summary[0].isolated, 1);
  EXPECT_THROW(s.watch(6, 1), std::out_of_range);  // the decision is not a family
}

TEST(SceneScore, RejectsBadArguments) {
  EXPECT_THROW(Scorer(0, kT, 0.1, 0), std::invalid_argument);
  EXPECT_THROW(Scorer(3, 0.0, 0.1, 0), std::invalid_argument);
  EXPECT_THROW(Scorer(3, kT, -1.0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace tauguard::sim
