// The eight IEC 61784-3 communication errors, each injected a few dozen times at random
// cycles into the simulated arm's CAN traffic (can_fault_campaign.hpp): every one detected
// in the cycle it reaches the receiver, the safe output asserted in that cycle's detector
// step, the modules stopped one cycle later, and no corrupted payload at the observer.
// bench_can_faults runs the same campaign with thousands per kind.
#include <gtest/gtest.h>

#include "can/receiver_faults.hpp"
#include "can_fault_campaign.hpp"

namespace tauguard::test {
namespace {

using hal::inprocess::CommError;
constexpr int kPerKind = 40;

const CampaignResult& campaign() {
  static const CampaignResult r = run_can_fault_campaign(kPerKind, 20261215);
  return r;
}

TEST(CanFaultInjection, EveryErrorDetectedAndStoppedInTheSameCycle) {
  const CampaignResult& r = campaign();
  std::printf("%s", format_campaign(r).c_str());
  for (int e = 0; e < hal::inprocess::kNumCommErrors; ++e) {
    const FaultKindResult& k = r.kind[e];
    const char* name = hal::inprocess::comm_error_name(static_cast<CommError>(e));
    EXPECT_EQ(k.injected, static_cast<std::uint64_t>(kPerKind)) << name;
    EXPECT_EQ(k.detected, k.injected) << name;
    EXPECT_EQ(k.asserted_in_time, k.injected) << name;
    EXPECT_EQ(k.modules_stopped, k.injected) << name;
    EXPECT_EQ(k.max_latency_cycles, 0u) << name;
  }
}

TEST(CanFaultInjection, NoCorruptedPayloadReachesTheObserver) {
  const CampaignResult& r = campaign();
  EXPECT_GT(r.cycles, 8u * kPerKind * 5);
  EXPECT_EQ(r.payload_mismatches, 0u);
  EXPECT_EQ(r.faults_without_injection, 0u);
  EXPECT_EQ(r.collisions, 0u);
  EXPECT_EQ(r.not_released, 0u);
}

// Each error is caught by the check the protocol document names for it.
TEST(CanFaultInjection, EachErrorIsCaughtByItsCheck) {
  using namespace hal::can;
  const CampaignResult& r = campaign();
  auto seen = [&](CommError e) { return r.kind[static_cast<int>(e)].codes_seen; };
  EXPECT_TRUE(seen(CommError::kCorruption) & kCanFaultCrc);
  EXPECT_TRUE(seen(CommError::kRepetition) & kCanFaultDuplicate);
  EXPECT_TRUE(seen(CommError::kRepetition) & kCanFaultSequence);
  EXPECT_TRUE(seen(CommError::kIncorrectSequence) & kCanFaultSequence);
  EXPECT_TRUE(seen(CommError::kLoss) & kCanFaultTimeout);
  EXPECT_EQ(seen(CommError::kLoss), static_cast<std::uint32_t>(kCanFaultTimeout));
  EXPECT_TRUE(seen(CommError::kDelay) & kCanFaultTimeout);
  EXPECT_TRUE(seen(CommError::kDelay) & kCanFaultLate);
  EXPECT_TRUE(seen(CommError::kInsertion) & kCanFaultUnexpectedId);
  EXPECT_TRUE(seen(CommError::kInsertion) & kCanFaultCrc);
  EXPECT_TRUE(seen(CommError::kMasquerade) & kCanFaultCrc);
  EXPECT_TRUE(seen(CommError::kAddressing) & kCanFaultCrc);
}

// The checks above can fail: a corruption sealed again with the right CRC (what a module
// with faulty software would send, outside what the black channel can see) is not detected
// by the receiver, and the campaign's payload check reports it.
TEST(CanFaultInjection, ControlResealedCorruptionIsCaughtByThePayloadCheck) {
  const CampaignResult r = run_can_fault_campaign(10, 99, /*reseal_control=*/true);
  const FaultKindResult& c = r.kind[static_cast<int>(CommError::kCorruption)];
  EXPECT_EQ(c.injected, 10u);
  EXPECT_LT(c.detected, c.injected);
  EXPECT_GT(r.payload_mismatches, 0u);
  // The other kinds are unaffected by the control.
  EXPECT_EQ(r.kind[static_cast<int>(CommError::kLoss)].detected, 10u);
}

}  // namespace
}  // namespace tauguard::test
