// The fault-injection campaign of docs/can-protocol.md: a simulated LWR at rest under
// gravity (seven emulated joint modules), the in-process bus split by a faulty gateway
// (hal/inprocess_can/fault_injector.hpp), the co-processor's CanJointBus feeding the
// fixed-point detector, and its stop broadcast back to the modules. Each of the eight
// IEC 61784-3 errors is injected `per_kind` times at random cycles, in random order, and
// every cycle is checked:
//   - detected: the receiver's fault code is non-zero in the cycle the error reaches it;
//   - asserted: the detector's safe output is set in that same cycle's step, and the
//     modules hear the stop broadcast in the next cycle's sync window;
//   - no corrupted payload: every Input the detector gets equals, bit for bit, what the
//     modules measured in the cycle its sequence names (a held sample keeps its cycle);
//   - no fault without an injection, no collision ever, and the stop released after reset.
// Used by test_can_fault_injection (a few dozen per kind) and bench_can_faults (thousands).
#pragma once

#include <cstdint>
#include <string>

#include "inprocess_can/fault_injector.hpp"

namespace tauguard::test {

struct FaultKindResult {
  std::uint64_t injected = 0;
  std::uint64_t detected = 0;           // receiver code non-zero in the promised cycle
  std::uint64_t asserted_in_time = 0;   // detector safe output in that cycle
  std::uint64_t modules_stopped = 0;    // stop broadcast heard by the modules one cycle later
  std::uint64_t max_latency_cycles = 0; // first safe-output cycle minus the promised one
  std::uint32_t codes_seen = 0;         // OR of the receiver's fault classes
};

struct CampaignResult {
  FaultKindResult kind[hal::inprocess::kNumCommErrors];
  std::uint64_t cycles = 0;
  std::uint64_t payload_mismatches = 0;  // Input values not equal to the named cycle's measurement
  std::uint64_t faults_without_injection = 0;
  std::uint64_t collisions = 0;          // the detector declared a collision (there is none)
  std::uint64_t not_released = 0;        // safe output (or a module's stop) still set after a clean reset
};

// `reseal_control`: the gateway's control mode (FaultyGateway::set_reseal_corruption), to
// show that the payload check finds what the safety layer is not meant to.
CampaignResult run_can_fault_campaign(int per_kind, std::uint64_t seed, bool reseal_control = false);

// One line per kind plus the totals, for the benchmark and test logs.
std::string format_campaign(const CampaignResult& r);

}  // namespace tauguard::test
