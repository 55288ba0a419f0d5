// A scene whose sensor data reach the detector over the CAN joint-module protocol
// (host_sim/can_link/): the emulated modules on the in-process bus, the co-processor's
// joint bus and stop broadcast, and the IEC 61784-3 communication errors injected into the
// running scene (docs/can-protocol.md, "Fault injection").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "tauguard/hal/can/receiver_faults.hpp"
#include "tauguard/host_sim/can_link/fault_campaign.hpp"
#include "tauguard/host_sim/scene/can_fault_runs.hpp"
#include "tauguard/host_sim/scene/run_scene.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"

namespace tauguard::sim {
namespace {

using hal::inprocess::CommError;
const std::string kRoot = TAUGUARD_SOURCE_DIR;

RunOptions quiet_can() {
  RunOptions o;
  o.progress = false;
  o.record_trace = false;
  o.bus = SensorBus::kCan;
  return o;
}

SceneSpec ci_scene() { return load_scene(kRoot + "/host_sim/scenes/ci-short-lwr.yaml"); }

// Over CAN the detector sees the protocol's formats (torques in steps of 1/128 N m instead
// of the Input's 2^-20): the same collision detected by the same families, within a few
// cycles, and not one cycle with a receiver fault.
TEST(SceneOverCan, DetectsLikeTheDirectPath) {
  const SceneSpec s = ci_scene();
  RunOptions direct = quiet_can();
  direct.bus = SensorBus::kDirect;
  const RunResult d = run_scene(s, direct);
  const RunResult c = run_scene(s, quiet_can());
  EXPECT_EQ(c.cycles, d.cycles);
  EXPECT_EQ(c.can_fault_cycles, 0u);
  EXPECT_EQ(c.faults_seen, 0u);
  EXPECT_EQ(c.can_frames, c.cycles * 2 * 7);  // a position and a torque frame per joint and cycle
  ASSERT_EQ(c.score.events.size(), 1u);
  for (int col = 0; col < kScoredColumns; ++col) {
    const ColumnSummary& dc = d.score.summary[static_cast<std::size_t>(col)];
    const ColumnSummary& cc = c.score.summary[static_cast<std::size_t>(col)];
    if (!dc.enabled) continue;
    EXPECT_EQ(cc.detected, dc.detected) << column_name(col);
    EXPECT_EQ(cc.false_alarms, dc.false_alarms) << column_name(col);
    if (dc.delay_median_s && cc.delay_median_s) {
      EXPECT_NEAR(*cc.delay_median_s, *dc.delay_median_s, 0.005) << column_name(col);
    }
  }
}

// Without injections every cycle's Input is, bit for bit, what the modules measured in that
// cycle, and the modules' stop state follows the detector's verdict one cycle later.
TEST(SceneOverCan, EveryInputIsTheModulesMeasurementOfItsCycle) {
  CanFaultSchedule checks(0, 1);
  RunOptions o = quiet_can();
  o.can_faults = &checks;
  const RunResult r = run_scene(ci_scene(), o);
  const CanFaultCampaignResult& c = checks.result();
  EXPECT_EQ(c.cycles, r.cycles);
  EXPECT_EQ(c.payload_mismatches, 0u);
  EXPECT_EQ(c.faults_without_injection, 0u);
  EXPECT_EQ(c.stop_mismatches, 0u);
  EXPECT_GT(c.collision_cycles, 0u);  // the scene's push: the stop was asserted and heard
  EXPECT_TRUE(c.all_passed());
}

// Over CAN the controller reacts when the modules take the stop broadcast: one cycle after
// the detector's verdict, and the clamping force still drops as on the direct path.
TEST(SceneOverCan, TheModulesStopReachesTheRobot) {
  const SceneSpec s = load_scene(kRoot + "/host_sim/scenes/reaction-lwr.yaml");
  RunOptions o = quiet_can();
  o.bus = SensorBus::kDirect;
  o.reaction = "stop";
  const RunResult direct = run_scene(s, o);
  o.bus = SensorBus::kCan;
  const RunResult can = run_scene(s, o);
  ASSERT_TRUE(direct.reacted);
  ASSERT_TRUE(can.reacted);
  EXPECT_GE(can.reaction_time_s, direct.reaction_time_s - 0.003);
  EXPECT_LE(can.reaction_time_s, direct.reaction_time_s + 0.005);
  EXPECT_LT(can.peak_contact_force_N, 1.1 * direct.peak_contact_force_N);
}

constexpr int kPerKind = 40;

// The campaign on the CI scene, checked in one test: each ctest case is its own process,
// and the campaign is most of the suite's time (half a minute under the sanitizers).
TEST(SceneCanFaults, CampaignInTheCiScene) {
  const CanFaultRuns runs = run_can_fault_campaign(ci_scene(), quiet_can(), kPerKind, 20261215);
  const CanFaultCampaignResult& r = runs.campaign;
  std::printf("%s", format_can_fault_campaign(r).c_str());

  // Every error detected and stopped in the cycle it reaches the receiver.
  for (int e = 0; e < hal::inprocess::kNumCommErrors; ++e) {
    const CanFaultKindResult& k = r.kind[e];
    const char* name = hal::inprocess::comm_error_name(static_cast<CommError>(e));
    EXPECT_EQ(k.injected, static_cast<std::uint64_t>(kPerKind)) << name;
    EXPECT_EQ(k.detected, k.injected) << name;
    EXPECT_EQ(k.asserted_in_time, k.injected) << name;
    EXPECT_EQ(k.modules_stopped, k.injected) << name;
    EXPECT_EQ(k.max_latency_cycles, 0u) << name;
  }

  // No corrupted payload reaches the observer, no fault without an injection.
  EXPECT_GT(r.cycles, 8u * kPerKind * 5);
  EXPECT_EQ(r.payload_mismatches, 0u);
  EXPECT_EQ(r.faults_without_injection, 0u);
  EXPECT_EQ(r.stop_mismatches, 0u);
  EXPECT_EQ(r.not_released, 0u);
  EXPECT_TRUE(r.all_passed());

  // Every error costs the detector one sample, and it steps its estimates over the gap
  // (docs/detector.md, "Lost samples"): the 320 errors leave the CI scene's detection as it
  // is without them, the push detected by every family and not one false alarm.
  for (int col = 0; col < kScoredColumns; ++col) {
    const ColumnSummary& c = runs.score.summary[static_cast<std::size_t>(col)];
    if (!c.enabled) continue;
    EXPECT_EQ(c.false_alarms, 0) << column_name(col);
    EXPECT_EQ(c.missed, 0) << column_name(col);
    EXPECT_GE(c.detected, 1) << column_name(col);
  }

  // Each error is caught by the check the protocol document names for it.
  using namespace hal::can;
  auto seen = [&](CommError e) { return r.kind[static_cast<int>(e)].codes_seen; };
  EXPECT_TRUE(seen(CommError::kCorruption) & kCanFaultCrc);
  EXPECT_TRUE(seen(CommError::kRepetition) & kCanFaultDuplicate);
  EXPECT_TRUE(seen(CommError::kRepetition) & kCanFaultSequence);
  EXPECT_TRUE(seen(CommError::kIncorrectSequence) & kCanFaultSequence);
  EXPECT_EQ(seen(CommError::kLoss), static_cast<std::uint32_t>(kCanFaultTimeout));
  EXPECT_TRUE(seen(CommError::kDelay) & kCanFaultTimeout);
  EXPECT_TRUE(seen(CommError::kDelay) & kCanFaultLate);
  EXPECT_TRUE(seen(CommError::kInsertion) & kCanFaultUnexpectedId);
  EXPECT_TRUE(seen(CommError::kInsertion) & kCanFaultCrc);
  EXPECT_TRUE(seen(CommError::kMasquerade) & kCanFaultCrc);
  EXPECT_TRUE(seen(CommError::kAddressing) & kCanFaultCrc);
}

// The checks can fail: a corruption sealed again with the right CRC (what a module with
// faulty software would send, outside what the black channel can see) is not detected by
// the receiver, and the payload check reports it.
TEST(SceneCanFaults, ControlResealedCorruptionIsCaughtByThePayloadCheck) {
  CanFaultSchedule schedule(10, 99);
  schedule.set_reseal_control(true);
  schedule.set_recovery_s(0.02);  // all 80 injections in one run of the scene
  RunOptions o = quiet_can();
  o.can_faults = &schedule;
  run_scene(ci_scene(), o);
  const CanFaultCampaignResult& r = schedule.result();
  const CanFaultKindResult& c = r.kind[static_cast<int>(CommError::kCorruption)];
  EXPECT_EQ(c.injected, 10u);
  EXPECT_LT(c.detected, c.injected);
  EXPECT_GT(r.payload_mismatches, 0u);
  EXPECT_FALSE(r.all_passed());
  EXPECT_EQ(r.kind[static_cast<int>(CommError::kLoss)].detected, 10u);  // the others are unaffected
}

// A campaign longer than the scene runs it again with the next seed, and a run too short
// for one injection is an error, not an endless loop.
TEST(SceneCanFaults, LongCampaignsRerunTheSceneAndShortScenesAreRefused) {
  RunOptions o = quiet_can();
  o.duration_s = 2.0;  // 2000 cycles: about 7 injections a run (0.25 s recovery each)
  const CanFaultRuns r = run_can_fault_campaign(ci_scene(), o, 20, 5);
  EXPECT_GE(r.campaign.runs, 3u);
  for (const CanFaultKindResult& k : r.campaign.kind) EXPECT_EQ(k.injected, 20u);
  EXPECT_TRUE(r.campaign.all_passed());
  EXPECT_NEAR(r.simulated_s, 2.0 * static_cast<double>(r.campaign.runs), 1e-9);
  o.duration_s = 0.005;
  EXPECT_THROW(run_can_fault_campaign(ci_scene(), o, 1, 5), std::runtime_error);
}

// Fault injection needs the CAN link.
TEST(SceneCanFaults, InjectionWithoutTheCanBusIsRefused) {
  CanFaultSchedule schedule(1, 1);
  RunOptions o = quiet_can();
  o.bus = SensorBus::kDirect;
  o.can_faults = &schedule;
  EXPECT_THROW(run_scene(ci_scene(), o), SceneError);
}

}  // namespace
}  // namespace tauguard::sim
