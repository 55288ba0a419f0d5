// The whole CAN path above the socket, on the in-process bus: emulated joint modules answer
// the co-processor's sync; CanJointBus checks and assembles their frames into the
// detector's Input; CanStopOutput's broadcast reaches the modules. Also the bus itself:
// the kernel's filter rule, error frames, queue overflow, time stamps.
#include <gtest/gtest.h>

#include <cstdint>

#include "tauguard/hal/can/can_joint_bus.hpp"
#include "tauguard/hal/can/can_stop_output.hpp"
#include "tauguard/hal/can/joint_module_emulator.hpp"
#include "tauguard/firmware/detector/arith.hpp"
#include "tauguard/firmware/detector/io.hpp"
#include "tauguard/hal/inprocess_can/inprocess_bus.hpp"
#include "tauguard/hal/interfaces/clock.hpp"
#include "tauguard/hal/interfaces/joint_bus.hpp"
#include "tauguard/hal/interfaces/safe_output.hpp"
#include "tauguard/hal/socketcan/linux_can_frame.hpp"

namespace tauguard::hal {
namespace {

using can::CanFrame;
using inprocess::InProcessBus;
using inprocess::InProcessEndpoint;
using inprocess::SimClock;
using Fx = detector::FixedArith;
constexpr int kN = 7;
constexpr std::uint16_t kCoprocessor = 0xC0DE;
constexpr std::uint16_t kModules[kN] = {0x1A01, 0x1A02, 0x1A03, 0x1A04, 0x1A05, 0x1A06, 0x1A07};

static_assert(Clock<SimClock>);
static_assert(can::CanChannel<InProcessEndpoint>);
static_assert(JointBus<can::CanJointBus<InProcessEndpoint>, detector::Input<Fx, kN>>);
static_assert(SafeOutput<can::CanStopOutput<InProcessEndpoint>>);

can::ReceiverConfig receiver_config() {
  can::ReceiverConfig c;
  c.joints = kN;
  for (int j = 0; j < kN; ++j) c.module_address[j] = kModules[j];
  c.deadline_us = 400;
  return c;
}

struct Arm {
  SimClock clock;
  InProcessBus bus{clock};
  InProcessEndpoint& coprocessor = bus.attach(socketcan::coprocessor_filters());
  InProcessEndpoint& modules_end = bus.attach(socketcan::module_filters());
  can::JointModuleBank<InProcessEndpoint, kN> modules{modules_end, kModules, kCoprocessor};
  can::CanJointBus<InProcessEndpoint> joint_bus{coprocessor, receiver_config(), kCoprocessor};
  can::CanStopOutput<InProcessEndpoint> stop{coprocessor, kCoprocessor};

  void measure(double t) {
    for (int j = 0; j < kN; ++j) modules.module(j).set_measurement({0.1 * j + t, 2.0 * j - t, -1.5 * j, 0});
  }
  // One 1 ms cycle: sync at the start, modules answer 100 us later, read at the deadline.
  std::uint32_t cycle(std::uint32_t k, detector::Input<Fx, kN>& in) {
    clock.set_us(1000ull * k);
    joint_bus.start_cycle(k, clock.now_us());
    clock.advance_us(100);
    modules.poll();
    clock.advance_us(300);
    return joint_bus.read(in);
  }
};

TEST(CanBus, ModulesToDetectorInput) {
  Arm arm;
  detector::Input<Fx, kN> in;
  for (std::uint32_t k = 1; k <= 50; ++k) {
    const double t = 0.001 * k;
    arm.measure(t);
    ASSERT_EQ(arm.cycle(k, in), 0u) << "cycle " << k;
    EXPECT_EQ(in.sequence, k);
    EXPECT_EQ(in.hal_fault, 0u);
    for (int j = 0; j < kN; ++j) {
      EXPECT_EQ(in.q[j], can::position_to_raw(0.1 * j + t));
      EXPECT_EQ(in.tau_s[j].raw, can::torque_to_raw(2.0 * j - t) * (1 << 13));
      EXPECT_EQ(in.tau_m[j].raw, can::torque_to_raw(-1.5 * j) * (1 << 13));
    }
  }
  EXPECT_EQ(arm.joint_bus.receiver().frames_accepted(), 50u * 2 * kN);
}

TEST(CanBus, QuantizationRoundsAndSaturates) {
  EXPECT_EQ(can::position_to_raw(1.0), 1 << 28);
  EXPECT_EQ(can::position_to_raw(100.0), INT32_MAX);
  EXPECT_EQ(can::torque_to_raw(1.0 / 256 + 1e-9), 1);
  EXPECT_EQ(can::torque_to_raw(-300.0), INT16_MIN);
  EXPECT_EQ(can::torque_to_raw(0.0 / 0.0), 0);
}

TEST(CanBus, ModuleThatMissesTheSyncTimesOut) {
  Arm arm;
  detector::Input<Fx, kN> in;
  arm.measure(0);
  ASSERT_EQ(arm.cycle(1, in), 0u);
  arm.clock.set_us(2000);
  // A corrupted sync: every module drops it and none answers.
  CanFrame sync = can::encode_sync(2, kCoprocessor);
  sync.data[2] ^= 4;
  InProcessEndpoint& rogue = arm.bus.attach({});
  rogue.send(sync);
  arm.modules.poll();
  EXPECT_EQ(arm.modules.module(0).rejected_frames(), 1u);
  EXPECT_EQ(arm.coprocessor.pending(), 0u);
}

TEST(CanBus, StopBroadcastReachesTheModules) {
  Arm arm;
  detector::Input<Fx, kN> in;
  arm.stop.broadcast(1);  // before any sync: refused
  arm.modules.poll();
  EXPECT_EQ(arm.modules.module(3).rejected_frames(), 1u);
  arm.cycle(1, in);
  arm.stop.set_cycle(1);
  arm.stop.broadcast(1);
  arm.modules.poll();
  EXPECT_FALSE(arm.modules.module(3).stop_commanded());
  StopReason r;
  r.collision = true;
  r.colliding_link = 4;
  r.fault = 0x40;
  r.hal_fault = can::kCanFaultCrc;
  arm.stop.assert_stop(r);  // sent at once
  EXPECT_TRUE(arm.stop.stop_asserted());
  arm.modules.poll();
  EXPECT_TRUE(arm.modules.module(3).stop_commanded());
  // A stop frame of another cycle (a replayed old "released") is refused.
  arm.coprocessor.send(can::encode_stop(0, {}, kCoprocessor));
  arm.modules.poll();
  EXPECT_TRUE(arm.modules.module(3).stop_commanded());
  const can::StopData& d = arm.modules.module(3).last_stop();
  EXPECT_EQ(d.flags, can::kStopAsserted | can::kStopCollision | can::kStopFault);
  EXPECT_EQ(d.link, 4);
  EXPECT_EQ(d.fault, 0x40u | (can::kCanFaultCrc << 8));
  arm.stop.release_stop();
  arm.stop.broadcast(1);
  arm.modules.poll();
  EXPECT_FALSE(arm.modules.module(3).stop_commanded());
}

TEST(CanBus, ModuleWatchdogStopsWithoutTheCoprocessor) {
  Arm arm;
  can::JointModuleEmulator& m = arm.modules.module(2);
  m.set_watchdog(2500);
  detector::Input<Fx, kN> in;
  for (std::uint32_t k = 1; k <= 5; ++k) {
    arm.measure(0);
    arm.cycle(k, in);
    arm.stop.broadcast(k);  // cycle 5's stays queued: the modules poll no more until cycle 9
    EXPECT_FALSE(m.check_watchdog(arm.clock.now_us())) << "cycle " << k;
  }
  // The co-processor falls silent after cycle 5's sync (5000 us): past 7500 us the module
  // stops on its own.
  arm.clock.set_us(7500);
  EXPECT_FALSE(m.check_watchdog(arm.clock.now_us()));
  arm.clock.set_us(7501);
  EXPECT_TRUE(m.check_watchdog(arm.clock.now_us()));
  EXPECT_TRUE(m.watchdog_stopped());
  // Cycle 5's late "released" stop (still queued) and a sync alone do not release it; the
  // stop frame of the fresh sync's cycle does.
  const std::uint32_t rejected = m.rejected_frames();
  arm.cycle(9, in);
  EXPECT_EQ(m.rejected_frames(), rejected + 1);  // cycle 5's stop
  EXPECT_TRUE(m.check_watchdog(arm.clock.now_us()));
  arm.stop.set_cycle(9);
  arm.stop.broadcast(9);
  arm.modules.poll();
  EXPECT_FALSE(m.check_watchdog(arm.clock.now_us()));
}

TEST(CanBus, FiltersFollowTheKernelRule) {
  const auto co = socketcan::coprocessor_filters();
  for (canid_t id = 0; id <= 0x7FF; ++id) {
    const bool joint_frame = (id >= 0x100 && id <= 0x10F) || (id >= 0x180 && id <= 0x18F);
    ASSERT_EQ(socketcan::filter_accepts(co, id), joint_frame) << "id " << id;
  }
  EXPECT_FALSE(socketcan::filter_accepts(co, 0x100 | CAN_EFF_FLAG));
  EXPECT_FALSE(socketcan::filter_accepts(co, 0x100 | CAN_RTR_FLAG));
  const auto mod = socketcan::module_filters();
  EXPECT_TRUE(socketcan::filter_accepts(mod, 0x080));
  EXPECT_TRUE(socketcan::filter_accepts(mod, 0x010));
  EXPECT_FALSE(socketcan::filter_accepts(mod, 0x081));
  // An inverted filter accepts everything but its match; no filter accepts nothing.
  EXPECT_TRUE(socketcan::filter_accepts({can_filter{0x123 | CAN_INV_FILTER, CAN_SFF_MASK}}, 0x124));
  EXPECT_FALSE(socketcan::filter_accepts({can_filter{0x123 | CAN_INV_FILTER, CAN_SFF_MASK}}, 0x123));
  EXPECT_FALSE(socketcan::filter_accepts({}, 0x123));
}

TEST(CanBus, FramesAreStampedAndFiltered) {
  SimClock clock;
  InProcessBus bus(clock);
  InProcessEndpoint& a = bus.attach({});
  InProcessEndpoint& b = bus.attach(socketcan::coprocessor_filters());
  clock.set_us(12345);
  CanFrame f = can::encode_position(2, 1, {7, 0}, 1);
  EXPECT_TRUE(a.send(f));
  CanFrame other;
  other.id = 0x200;
  other.dlc = 1;
  EXPECT_TRUE(a.send(other));  // filtered out at b
  CanFrame got;
  ASSERT_TRUE(b.receive(got));
  EXPECT_EQ(got.id, f.id);
  EXPECT_EQ(got.timestamp_us, 12345u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(got.data[i], f.data[i]);
  EXPECT_FALSE(b.receive(got));
  EXPECT_FALSE(a.receive(got));  // a node does not hear itself
  a.set_bus_off(true);
  EXPECT_FALSE(a.send(f));
}

TEST(CanBus, ErrorFramesAndOverflowReachTheReceiver) {
  SimClock clock;
  InProcessBus bus(clock);
  InProcessEndpoint& tx = bus.attach({});
  InProcessEndpoint& rx = bus.attach(socketcan::coprocessor_filters(), CAN_ERR_MASK, 2);
  InProcessEndpoint& deaf = bus.attach(socketcan::coprocessor_filters(), 0);
  bus.raise_error(can::kCanErrorBusOff | can::kCanErrorPassive);
  CanFrame got;
  ASSERT_TRUE(rx.receive(got));
  EXPECT_EQ(got.error, can::kCanErrorBusOff | can::kCanErrorPassive);
  EXPECT_FALSE(deaf.receive(got));  // error mask 0: no error frames
  for (int i = 0; i < 3; ++i) tx.send(can::encode_position(0, i, {i, 0}, 1));
  EXPECT_EQ(rx.frames_dropped(), 1u);
  ASSERT_TRUE(rx.receive(got));
  EXPECT_EQ(got.error, can::kCanErrorRxOverflow);
  ASSERT_TRUE(rx.receive(got));
  EXPECT_EQ(got.error, 0u);
  // ... and the receiver turns it into a bus fault.
  can::CycleReceiver r(receiver_config());
  r.begin_cycle(1, 0);
  CanFrame overflow;
  overflow.error = can::kCanErrorRxOverflow;
  r.accept(overflow);
  can::JointSample s;
  EXPECT_TRUE(r.end_cycle(s) & can::kCanFaultBusError);
}

TEST(CanBus, ErrorFrameConversionRoundTrips) {
  for (std::uint32_t bits : {can::kCanErrorBus, can::kCanErrorPassive, can::kCanErrorBusOff, can::kCanErrorRxOverflow,
                             can::kCanErrorOther}) {
    CanFrame f;
    ASSERT_TRUE(socketcan::from_linux(socketcan::error_to_linux(bits), 5, f));
    EXPECT_EQ(f.error, bits);
  }
  can_frame ext{};
  ext.can_id = 0x100 | CAN_EFF_FLAG;
  CanFrame f;
  EXPECT_FALSE(socketcan::from_linux(ext, 0, f));
}

}  // namespace
}  // namespace tauguard::hal
