#include "tauguard/hal/can/cycle_receiver.hpp"

#include "tauguard/hal/can/protocol.hpp"

namespace tauguard::hal::can {

bool CycleReceiver::valid(const ReceiverConfig& config) {
  return config.joints >= 1 && config.joints <= kMaxJoints && config.deadline_us > 0;
}

void CycleReceiver::begin_cycle(std::uint32_t cycle, std::uint64_t sync_time_us) {
  if (open_) fault_ |= kCanFaultNoCycle;  // the previous cycle was never ended
  carried_ |= fault_;
  open_ = true;
  cycle_ = cycle;
  start_us_ = sync_time_us;
  fault_ = 0;
  position_seen_ = torque_seen_ = 0;
  pending_ = good_;
  pending_.cycle = cycle;
}

void CycleReceiver::accept(const CanFrame& frame) {
  if (frame.error != 0) {
    reject(kCanFaultBusError);
    return;
  }
  int joint = -1;
  const FrameKind kind = classify(frame.id, joint);
  // Sync and stop are this node's own frames (a socket does not receive its own): anyone
  // else sending them is an insertion.
  if (kind != FrameKind::kPosition && kind != FrameKind::kTorque) {
    reject(kCanFaultUnexpectedId);
    return;
  }
  if (joint >= cfg_.joints) {
    reject(kCanFaultUnexpectedId);
    return;
  }
  const std::uint32_t jbit = joint_fault_bit(joint);
  if (!open_) {  // after the deadline and before the next sync: late by definition
    carried_ |= kCanFaultLate | jbit;
    return;
  }
  if (frame.dlc != kFrameBytes) {
    reject(kCanFaultLength | jbit);
    return;
  }
  if (!crc_matches(frame, cfg_.module_address[joint])) {
    reject(kCanFaultCrc | jbit);
    return;
  }
  if (frame.timestamp_us < start_us_ || frame.timestamp_us - start_us_ > cfg_.deadline_us) {
    reject(kCanFaultLate | jbit);
    return;
  }
  if (sequence_of(frame) != static_cast<std::uint8_t>(cycle_)) {
    reject(kCanFaultSequence | jbit);
    return;
  }
  std::uint32_t& seen = kind == FrameKind::kPosition ? position_seen_ : torque_seen_;
  const std::uint32_t slot = 1u << joint;
  if (seen & slot) {
    reject(kCanFaultDuplicate | jbit);
    return;
  }
  seen |= slot;
  ++frames_accepted_;
  std::uint8_t status = 0;
  if (kind == FrameKind::kPosition) {
    const PositionData d = decode_position(frame);
    pending_.q[joint] = d.q;
    status = d.status;
  } else {
    const TorqueData d = decode_torque(frame);
    pending_.tau_s[joint] = d.tau_s;
    pending_.tau_m[joint] = d.tau_m;
    status = d.status;
  }
  pending_.status[joint] = status;
  if (status & (kStatusFaultMask | kStatusReservedMask)) reject(kCanFaultModuleStatus | jbit);
}

std::uint32_t CycleReceiver::end_cycle(JointSample& out) {
  std::uint32_t code = carried_;
  carried_ = 0;
  if (!open_) {
    code |= kCanFaultNoCycle;
  } else {
    code |= fault_;
    const std::uint32_t all = (1u << cfg_.joints) - 1u;
    const std::uint32_t missing = all & ~(position_seen_ & torque_seen_);
    if (missing != 0) code |= kCanFaultTimeout | (missing << kFaultJointShift);
  }
  open_ = false;
  fault_ = 0;
  if (code == 0) good_ = pending_;
  out = good_;
  for (int b = 0; b < kNumReceiverFaults; ++b) {
    if (code & (1u << b)) ++counts_[b];
  }
  return code;
}

}  // namespace tauguard::hal::can
