// The receiver (hal/can/cycle_receiver.hpp): a clean cycle delivers the transmitted values;
// every check turns its violation into its own fault code, with the joint named; and a
// faulty cycle never delivers anything but the last good sample.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "tauguard/hal/can/cycle_receiver.hpp"
#include "tauguard/hal/can/detector_input.hpp"
#include "tauguard/hal/can/protocol.hpp"

namespace tauguard::hal::can {
namespace {

constexpr int kJoints = 3;
constexpr std::uint16_t kAddress[kJoints] = {0x1111, 0x2222, 0x3333};
constexpr std::uint32_t kDeadline = 500;
constexpr std::uint64_t kPeriod = 1000;

ReceiverConfig config() {
  ReceiverConfig c;
  c.joints = kJoints;
  for (int j = 0; j < kJoints; ++j) c.module_address[j] = kAddress[j];
  c.deadline_us = kDeadline;
  return c;
}

// The values every module sends in cycle k (distinct per cycle and joint).
PositionData position_of(std::uint32_t k, int j) { return {static_cast<std::int32_t>(1000 * k + 10 * j - 77777), 0}; }
TorqueData torque_of(std::uint32_t k, int j) {
  return {static_cast<std::int16_t>(3 * k + j), static_cast<std::int16_t>(-5 * static_cast<int>(k) - j), 0};
}

std::vector<CanFrame> frames_of(std::uint32_t k) {
  std::vector<CanFrame> v;
  for (int j = 0; j < kJoints; ++j) {
    CanFrame p = encode_position(j, k, position_of(k, j), kAddress[j]);
    CanFrame t = encode_torque(j, k, torque_of(k, j), kAddress[j]);
    p.timestamp_us = t.timestamp_us = k * kPeriod + 100 + 20 * j;
    v.push_back(p);
    v.push_back(t);
  }
  return v;
}

struct Rx {
  CycleReceiver rx{config()};
  JointSample sample;
  std::uint32_t run(std::uint32_t k, const std::vector<CanFrame>& frames) {
    rx.begin_cycle(k, k * kPeriod);
    for (const CanFrame& f : frames) rx.accept(f);
    return rx.end_cycle(sample);
  }
  void expect_sample_of(std::uint32_t k) const {
    EXPECT_EQ(sample.cycle, k);
    for (int j = 0; j < kJoints; ++j) {
      EXPECT_EQ(sample.q[j], position_of(k, j).q) << "joint " << j;
      EXPECT_EQ(sample.tau_s[j], torque_of(k, j).tau_s) << "joint " << j;
      EXPECT_EQ(sample.tau_m[j], torque_of(k, j).tau_m) << "joint " << j;
    }
  }
};

// Cycle 1 clean, then cycle 2 with `frames`: its code, and the held sample of cycle 1.
std::uint32_t second_cycle(const std::vector<CanFrame>& frames) {
  Rx r;
  EXPECT_EQ(r.run(1, frames_of(1)), 0u);
  const std::uint32_t code = r.run(2, frames);
  if (code != 0) r.expect_sample_of(1);
  return code;
}

TEST(CanReceiver, CleanCyclesDeliverTheTransmittedValues) {
  Rx r;
  for (std::uint32_t k = 1; k <= 300; ++k) {  // past the 8-bit counter's wrap
    ASSERT_EQ(r.run(k, frames_of(k)), 0u) << "cycle " << k;
    r.expect_sample_of(k);
  }
  EXPECT_EQ(r.rx.frames_accepted(), 300u * 2 * kJoints);
}

TEST(CanReceiver, FrameOrderDoesNotMatter) {
  std::vector<CanFrame> f = frames_of(2);
  std::vector<CanFrame> reversed(f.rbegin(), f.rend());
  EXPECT_EQ(second_cycle(reversed), 0u);
}

TEST(CanReceiver, CorruptedFrameIsACrcFault) {
  std::vector<CanFrame> f = frames_of(2);
  f[2].data[1] ^= 0x10;  // joint 1's position
  EXPECT_EQ(second_cycle(f), kCanFaultCrc | kCanFaultTimeout | joint_fault_bit(1));
}

TEST(CanReceiver, MasqueradeIsACrcFault) {
  std::vector<CanFrame> f = frames_of(2);
  // Right identifier, layout and counter, sealed by another node.
  f[4] = encode_position(2, 2, {42, 0}, 0xBEEF);
  f[4].timestamp_us = 2 * kPeriod + 200;
  EXPECT_EQ(second_cycle(f), kCanFaultCrc | kCanFaultTimeout | joint_fault_bit(2));
}

TEST(CanReceiver, AddressingErrorIsACrcFault) {
  std::vector<CanFrame> f = frames_of(2);
  f[0].id = position_id(1);  // joint 0's frame under joint 1's identifier
  // Refused by the CRC (it covers the identifier) before it could take joint 1's slot.
  EXPECT_EQ(second_cycle(f), kCanFaultCrc | kCanFaultTimeout | joint_fault_bit(0) | joint_fault_bit(1));
}

TEST(CanReceiver, OldFrameIsASequenceFault) {
  std::vector<CanFrame> f = frames_of(2);
  CanFrame old = frames_of(1)[3];  // joint 1's torque of cycle 1
  old.timestamp_us = f[3].timestamp_us;
  f[3] = old;
  EXPECT_EQ(second_cycle(f), kCanFaultSequence | kCanFaultTimeout | joint_fault_bit(1));
}

TEST(CanReceiver, CounterWrapReplayIsCaughtAsADuplicate) {
  // A frame replayed exactly 256 cycles later has the right 8-bit counter, and its time
  // stamp is its new reception time, so neither check sees it. What protects the sample is
  // the slot: the real frame arrives too (docs/can-protocol.md, "Limits").
  std::vector<CanFrame> f = frames_of(258);
  CanFrame replay = frames_of(2)[0];
  replay.timestamp_us = 258 * kPeriod + 50;
  f.push_back(replay);
  Rx r;
  EXPECT_EQ(r.run(257, frames_of(257)), 0u);
  EXPECT_EQ(r.run(258, f), kCanFaultDuplicate | joint_fault_bit(0));
  r.expect_sample_of(257);
}

TEST(CanReceiver, RepeatedFrameIsADuplicateFault) {
  std::vector<CanFrame> f = frames_of(2);
  f.push_back(f[5]);
  EXPECT_EQ(second_cycle(f), kCanFaultDuplicate | joint_fault_bit(2));
}

TEST(CanReceiver, LostFrameIsATimeout) {
  std::vector<CanFrame> f = frames_of(2);
  f.erase(f.begin() + 1);  // joint 0's torque
  EXPECT_EQ(second_cycle(f), kCanFaultTimeout | joint_fault_bit(0));
  EXPECT_EQ(second_cycle({}), kCanFaultTimeout | joint_fault_bit(0) | joint_fault_bit(1) | joint_fault_bit(2));
}

TEST(CanReceiver, FrameAfterTheDeadlineIsLate) {
  std::vector<CanFrame> f = frames_of(2);
  f[2].timestamp_us = 2 * kPeriod + kDeadline + 1;
  EXPECT_EQ(second_cycle(f), kCanFaultLate | kCanFaultTimeout | joint_fault_bit(1));
  f[2].timestamp_us = 2 * kPeriod + kDeadline;  // exactly at the deadline: in time
  EXPECT_EQ(second_cycle(f), 0u);
  f[2].timestamp_us = 2 * kPeriod - 1;  // stamped before this cycle's sync
  EXPECT_EQ(second_cycle(f), kCanFaultLate | kCanFaultTimeout | joint_fault_bit(1));
}

TEST(CanReceiver, FrameBetweenCyclesIsReportedWithTheNextCycle) {
  Rx r;
  EXPECT_EQ(r.run(1, frames_of(1)), 0u);
  r.rx.accept(frames_of(1)[4]);  // after end_cycle(1), before begin_cycle(2)
  EXPECT_EQ(r.run(2, frames_of(2)), kCanFaultLate | joint_fault_bit(2));
  r.expect_sample_of(1);
  EXPECT_EQ(r.run(3, frames_of(3)), 0u);
  r.expect_sample_of(3);
}

TEST(CanReceiver, UnexpectedIdentifiersAreFaults) {
  std::vector<CanFrame> f = frames_of(2);
  CanFrame extra_joint = encode_position(kJoints, 2, {1, 0}, 0x4444);  // joint 3 is not configured
  extra_joint.timestamp_us = 2 * kPeriod + 10;
  std::vector<CanFrame> g = f;
  g.push_back(extra_joint);
  EXPECT_EQ(second_cycle(g), kCanFaultUnexpectedId);
  for (std::uint16_t id : {kIdSync, kIdStop, std::uint16_t{0x200}}) {
    CanFrame foreign;
    foreign.id = id;
    foreign.dlc = 8;
    foreign.timestamp_us = 2 * kPeriod + 10;
    g = f;
    g.push_back(foreign);
    EXPECT_EQ(second_cycle(g), kCanFaultUnexpectedId) << "id " << id;
  }
}

TEST(CanReceiver, WrongLengthIsALengthFault) {
  std::vector<CanFrame> f = frames_of(2);
  f[1].dlc = 6;
  EXPECT_EQ(second_cycle(f), kCanFaultLength | kCanFaultTimeout | joint_fault_bit(0));
}

TEST(CanReceiver, ModuleStatusFaultAndReservedBits) {
  for (std::uint8_t status : {std::uint8_t{kStatusTorqueSensorFault}, std::uint8_t{0x80}}) {
    std::vector<CanFrame> f = frames_of(2);
    TorqueData t = torque_of(2, 1);
    t.status = status;
    f[3] = encode_torque(1, 2, t, kAddress[1]);
    f[3].timestamp_us = 2 * kPeriod + 100;
    EXPECT_EQ(second_cycle(f), kCanFaultModuleStatus | joint_fault_bit(1)) << "status " << int(status);
  }
  // Information bits are not faults.
  std::vector<CanFrame> f = frames_of(2);
  f[0] = encode_position(0, 2, {position_of(2, 0).q, kStatusBrakeReleased}, kAddress[0]);
  f[0].timestamp_us = 2 * kPeriod + 100;
  EXPECT_EQ(second_cycle(f), 0u);
}

TEST(CanReceiver, ErrorFrameIsABusFault) {
  std::vector<CanFrame> f = frames_of(2);
  CanFrame err;
  err.error = kCanErrorBusOff;
  f.push_back(err);
  EXPECT_EQ(second_cycle(f), kCanFaultBusError);
}

TEST(CanReceiver, BrokenScheduleIsANoCycleFault) {
  Rx r;
  EXPECT_EQ(r.rx.end_cycle(r.sample), kCanFaultNoCycle | 0u);
  EXPECT_EQ(r.run(1, frames_of(1)), 0u);
  r.rx.begin_cycle(2, 2 * kPeriod);  // never ended
  // Cycle 3's own frames are complete; the lost end of cycle 2 alone faults it.
  EXPECT_EQ(r.run(3, frames_of(3)), static_cast<std::uint32_t>(kCanFaultNoCycle));
  r.expect_sample_of(1);
}

TEST(CanReceiver, RecoversAndCountsFaults) {
  Rx r;
  EXPECT_EQ(r.run(1, frames_of(1)), 0u);
  std::vector<CanFrame> f = frames_of(2);
  f[0].data[0] ^= 1;
  EXPECT_NE(r.run(2, f), 0u);
  EXPECT_EQ(r.run(3, frames_of(3)), 0u);
  r.expect_sample_of(3);
  EXPECT_EQ(r.rx.fault_count(0), 1u);  // crc
  EXPECT_EQ(r.rx.fault_count(3), 1u);  // timeout
  EXPECT_EQ(r.rx.fault_count(1), 0u);
  EXPECT_STREQ(receiver_fault_name(0), "crc");
  EXPECT_STREQ(receiver_fault_name(9), "no-cycle");
}

TEST(CanReceiver, ConfigurationLimits) {
  ReceiverConfig c = config();
  EXPECT_TRUE(CycleReceiver::valid(c));
  c.joints = kMaxJoints + 1;
  EXPECT_FALSE(CycleReceiver::valid(c));
  c.joints = 0;
  EXPECT_FALSE(CycleReceiver::valid(c));
  c = config();
  c.deadline_us = 0;
  EXPECT_FALSE(CycleReceiver::valid(c));
}

// The bridge to the detector: both arithmetics see exactly the transmitted values.
TEST(CanReceiver, FillsTheDetectorInput) {
  JointSample s;
  s.cycle = 77;
  s.q[0] = -(1 << 28);  // -1 rad
  s.q[1] = 3 << 26;     // 0.75 rad
  s.tau_s[0] = -128 * 100;  // -100 N m
  s.tau_m[1] = 1;           // 1/128 N m
  detector::Input<detector::FixedArith, 2> fx;
  fill_input(s, 0x42, fx);
  EXPECT_EQ(fx.sequence, 77u);
  EXPECT_EQ(fx.hal_fault, 0x42u);
  EXPECT_EQ(fx.q[0], detector::FixedArith::angle(-1.0));
  EXPECT_EQ(fx.q[1], detector::FixedArith::angle(0.75));
  EXPECT_EQ(fx.tau_s[0].raw, detector::FixedArith::signal(-100.0).raw);
  EXPECT_EQ(fx.tau_m[1].raw, detector::FixedArith::signal(1.0 / 128).raw);
  detector::Input<detector::DoubleArith, 2> db;
  fill_input(s, 0, db);
  EXPECT_EQ(db.q[1], 0.75);
  EXPECT_EQ(db.tau_s[0], -100.0);
  EXPECT_EQ(db.tau_m[1], 1.0 / 128);
  EXPECT_EQ(db.hal_fault, 0u);
}

}  // namespace
}  // namespace tauguard::hal::can
