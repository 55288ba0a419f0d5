// Fault injection into a running scene (docs/can-protocol.md, "Fault injection"): each of
// the eight IEC 61784-3 communication errors injected `per_kind` times, in random order and
// at random cycles, into the CAN traffic of a scene run over the CAN link
// (can_sensor_link.hpp), and every cycle checked:
//   - detected: the receiver's fault code is non-zero in the cycle the error reaches it;
//   - asserted: in that same cycle's step the detector latches its HAL fault and sets the
//     safe output, and the modules hear the stop in the next cycle, before its sync;
//   - no corrupted payload: every Input equals, bit for bit, what the modules measured in
//     the cycle its sequence names, and a cycle without fault code is that cycle's sample;
//   - no fault code in a cycle without an injection, and after the reset that follows each
//     injection none of the faults a lost cycle raises (HAL check, sequence jump, stale
//     input) is latched any more. Faults of the scene's own motion (an implausible
//     acceleration in a hard collision, say) are reported, not counted against the bus.
// Each injection is followed by a recovery time (default 0.25 s, five time constants of
// the observers' K_I = 20) before the reset: a lost cycle leaves the detector's estimates
// one sample short, and a reset before that has decayed would count the transient as a
// collision (docs/can-protocol.md measures both).
// The robot keeps moving through all of it (the scene's reaction is off), so that the
// errors hit a robot in motion, with its collisions, and not a robot at rest.
//
// The schedule lives across runs: a campaign longer than one scene runs the scene again
// with the next seed (run_can_fault_campaign), and an injection cut off by the end of a run
// is not counted and goes back into the plan.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "tauguard/hal/inprocess_can/fault_injector.hpp"

namespace tauguard::sim {

struct CanFaultKindResult {
  std::uint64_t injected = 0;
  std::uint64_t detected = 0;            // receiver code non-zero in the promised cycle
  std::uint64_t asserted_in_time = 0;    // HAL fault latched and safe output set in that cycle
  std::uint64_t modules_stopped = 0;     // the modules heard the stop in the next cycle
  std::uint64_t max_latency_cycles = 0;  // first safe-output cycle minus the promised one
  std::uint32_t codes_seen = 0;          // OR of the receiver's fault classes
};

struct CanFaultCampaignResult {
  CanFaultKindResult kind[hal::inprocess::kNumCommErrors];
  std::uint64_t runs = 0;
  std::uint64_t cycles = 0;
  std::uint64_t payload_mismatches = 0;        // an Input not equal to its cycle's measurement
  std::uint64_t faults_without_injection = 0;  // receiver code outside an injection's window
  std::uint64_t stop_mismatches = 0;           // modules' stop state != last cycle's safe output
  std::uint64_t not_released = 0;              // a communication fault still latched after a reset
  std::uint32_t latched_after_reset = 0;       // OR of every fault latched after a reset (Fault bits)
  std::uint64_t collision_cycles = 0;          // cycles the detector declared a collision
  std::uint64_t interrupted = 0;               // injections cut off by a run's end (not counted)

  bool all_passed() const;
};

// What one cycle of the scene showed the campaign.
struct CanCycleObservation {
  std::uint32_t code = 0;        // the receiver's fault code
  std::int64_t reaches = -1;     // the cycle an error injected now reaches the receiver
  bool fresh = false;            // the Input's sequence is this cycle's
  bool payload_ok = false;       // CanSensorLink::payload_matches
  bool safe_output = false;
  bool faults_latched_hal = false;  // Output::latched_faults has kFaultHalCheck
  std::uint32_t latched_faults = 0; // Output::latched_faults
  bool collision_now = false;
  bool stop_heard = false;       // the modules' stop state when they polled this cycle
};

class CanFaultSchedule {
 public:
  // per_kind 0: no injections, only the checks (a clean run over the CAN link).
  CanFaultSchedule(int per_kind, std::uint64_t seed);

  // The detector's faults that a lost or late cycle raises (firmware/detector/families.hpp).
  static const std::uint32_t kCommunicationFaults;

  // A new run begins (cycle numbers restart at 0, the detector is new).
  void begin_run(double control_period_s);
  // The clean time between an injection's window and the detector's reset.
  void set_recovery_s(double s) { recovery_s_ = s; }
  // Before cycle k's exchange: the error to inject in this cycle, or nullptr.
  const hal::inprocess::CommError* before_cycle(std::uint64_t k);
  // Whether cycle k's Input carries the detector's reset.
  bool reset_now(std::uint64_t k) const { return phase_ == Phase::kReset && k == phase_cycle_; }
  // After the detector's step of cycle k.
  void after_step(std::uint64_t k, const CanCycleObservation& o);
  // The run ended: an injection still in its window goes back into the plan.
  void end_run();

  bool done() const { return next_ >= plan_.size() && phase_ == Phase::kGap; }

  // A control for the tests, not a communication error: corruption sealed again with the
  // real module's CRC (FaultyGateway::set_reseal_corruption), which the safety layer cannot
  // see by design and the payload check must.
  void set_reseal_control(bool on) { reseal_control_ = on; }
  bool reseal_control() const { return reseal_control_; }
  const CanFaultCampaignResult& result() const { return result_; }

 private:
  enum class Phase { kGap, kInject, kWindow, kClean, kReset, kAfterReset };
  void start_gap();

  std::vector<hal::inprocess::CommError> plan_;
  std::size_t next_ = 0;
  bool reseal_control_ = false;
  std::mt19937_64 rng_;
  CanFaultCampaignResult result_;

  Phase phase_ = Phase::kGap;
  std::uint64_t phase_cycle_ = 0;  // the cycle the phase acts in (kInject, kClean, kReset, ...)
  int gap_left_ = 0;
  double recovery_s_ = 0.25;
  std::uint64_t recovery_cycles_ = 1, clean_left_ = 0;
  bool have_previous_ = false;
  bool previous_safe_ = false;
  // The injection in flight.
  hal::inprocess::CommError error_{};
  std::uint64_t promised_ = 0, window_end_ = 0, first_safe_ = 0;
  bool first_safe_seen_ = false, detected_ = false, in_time_ = false, heard_ = false;
  std::uint32_t codes_ = 0;
};

// One line per kind plus the totals.
std::string format_can_fault_campaign(const CanFaultCampaignResult& r);

}  // namespace tauguard::sim
