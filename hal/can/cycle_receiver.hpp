// The safety co-processor's receiving end of the joint-module protocol: it collects one
// cycle's joint frames into one joint sample, and turns every failed check into a fault
// code (receiver_faults.hpp) instead of data. A frame that fails any check never reaches
// the sample; a cycle with any fault delivers the last good sample unchanged (same cycle
// number, so the detector does not integrate it again) together with the fault code.
//
// Per cycle:  begin_cycle(k, t_sync)  -- the co-processor has just sent the sync of cycle k
//             accept(frame) ...       -- every frame the bus delivered
//             end_cycle(sample)       -- at the deadline: the sample and the fault code
//
// Plain, allocation-free code: it builds for the MCU.
#pragma once

#include <cstdint>

#include "tauguard/hal/can/can_frame.hpp"
#include "tauguard/hal/can/receiver_faults.hpp"

namespace tauguard::hal::can {

inline constexpr int kMaxJoints = 8;  // the fault code has 8 joint bits

struct ReceiverConfig {
  int joints = 0;                                    // 1..kMaxJoints, joints 0..joints-1
  std::uint16_t module_address[kMaxJoints] = {};     // each module's safety address
  std::uint32_t deadline_us = 0;                     // frames are due this long after the sync
};

// One cycle's joint data, raw (protocol.hpp scaling).
struct JointSample {
  std::uint32_t cycle = 0;  // the cycle the data belongs to
  std::int32_t q[kMaxJoints] = {};      // Q28 rad
  std::int16_t tau_s[kMaxJoints] = {};  // Q7 N m
  std::int16_t tau_m[kMaxJoints] = {};  // Q7 N m
  std::uint8_t status[kMaxJoints] = {};
};

class CycleReceiver {
 public:
  // Returns false for a configuration it cannot run (joints out of range, deadline 0).
  static bool valid(const ReceiverConfig& config);
  explicit CycleReceiver(const ReceiverConfig& config) : cfg_(config) {}

  void begin_cycle(std::uint32_t cycle, std::uint64_t sync_time_us);
  void accept(const CanFrame& frame);
  // The cycle's fault code (0: every check passed); `out` is this cycle's sample when 0,
  // else the last good one.
  std::uint32_t end_cycle(JointSample& out);

  // Cycles ended with each fault class, for telemetry (index = bit number).
  std::uint32_t fault_count(int bit) const { return (bit >= 0 && bit < kNumReceiverFaults) ? counts_[bit] : 0; }
  std::uint32_t frames_accepted() const { return frames_accepted_; }

 private:
  void reject(std::uint32_t code) { fault_ |= code; }

  ReceiverConfig cfg_;
  bool open_ = false;
  std::uint32_t cycle_ = 0;
  std::uint64_t start_us_ = 0;
  std::uint32_t fault_ = 0;    // this cycle's
  std::uint32_t carried_ = 0;  // seen between cycles, reported with the next one
  std::uint32_t position_seen_ = 0, torque_seen_ = 0;  // joint bit masks
  JointSample pending_{}, good_{};
  std::uint32_t counts_[kNumReceiverFaults] = {};
  std::uint32_t frames_accepted_ = 0;
};

}  // namespace tauguard::hal::can
