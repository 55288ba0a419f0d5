// A downstream firmware image over the installed tauguard package: the fixed-point detector
// of a robot of this project's own (robot/arm3_detector.yaml, generated at build time by the
// package's tauguard-gen) on a Cortex-M4F, run under QEMU (mps2-an386) with semihosting.
//
// The arm is held still at one pose for 3 s at 1 kHz while the motors deliver exactly the
// gravity torques the generated model gives there; from 1.5 s on an external torque of 15 N m
// pushes on the shoulder, which the controller holds against, so the motor torque falls by
// it. The joint data travels as the CAN joint-module protocol's frames (docs/can-protocol.md):
// each cycle the three modules' position and torque frames, sealed with their addresses, go
// through the package's cycle receiver into the detector's Input, as on a co-processor. The
// image prints what the detector decided and exits with 0 if it saw no collision and no fault
// before the push and the push on the shoulder within 50 ms after it, 1 otherwise.
#include <cstdint>

#include "arm3/arm3_detector.hpp"
#include "detector/detector.hpp"
#include "tauguard/hal/can/cycle_receiver.hpp"
#include "tauguard/hal/can/detector_input.hpp"
#include "tauguard/hal/can/protocol.hpp"
#include "tauguard/hal/mps2/board.hpp"
#include "tauguard/hal/semihosting/semihosting.hpp"
#include "tauguard/toolchain/mcu/startup/startup.hpp"

namespace {

namespace det = tauguard::detector;
namespace sh = tauguard::hal::semihosting;
namespace can = tauguard::hal::can;
using A = det::FixedArith;
using Model = det::models::arm3::Model<A>;
constexpr int kJoints = Model::kDof;

// Made by the compiler from doubles (no floating point at run time).
constexpr A::Angle kPose[kJoints] = {A::angle(0.4), A::angle(0.6), A::angle(-0.9)};
constexpr A::Signal kPush = A::signal(15.0);  // N m on the shoulder
constexpr std::uint32_t kCycles = 3000, kPushCycle = 1500, kLatestDetection = kPushCycle + 50;
constexpr int kPushedJoint = 1;  // 0-based: the shoulder

det::Detector<A, Model> g_detector{det::robots::arm3::kFixedConfig};

constexpr std::uint16_t kModuleAddress[kJoints] = {0x101, 0x102, 0x103};
constexpr std::uint32_t kDeadlineUs = 500;  // frames are due within 0.5 ms of the sync
constexpr can::ReceiverConfig receiver_config() {
  can::ReceiverConfig c;
  c.joints = kJoints;
  c.deadline_us = kDeadlineUs;
  for (int j = 0; j < kJoints; ++j) c.module_address[j] = kModuleAddress[j];
  return c;
}
can::CycleReceiver g_receiver{receiver_config()};

// A Q20 torque as the protocol's Q7 (rounded).
std::int16_t to_q7(A::Signal s) { return static_cast<std::int16_t>((s.raw + (1 << 12)) >> 13); }

void say(const char* text) { sh::write_console(text); }

void say_number(std::uint32_t n) {
  char digits[12];
  int i = 11;
  digits[i] = '\0';
  do {
    digits[--i] = static_cast<char>('0' + n % 10);
    n /= 10;
  } while (n != 0 && i > 0);
  say(digits + i);
}

}  // namespace

int main() {
  // The gravity torques at the pose, from the generated model through the detector's binding.
  A::Signal qd[kJoints] = {}, p[kJoints], ctqd[kJoints], g[kJoints];
  tauguard::fx::Status status{};
  Model::observer_terms(kPose, qd, p, ctqd, g, status);

  det::Input<A, kJoints> in{};
  bool false_alarm = false, hal_fault = false;
  for (std::uint32_t k = 0; k < kCycles; ++k) {
    const std::uint32_t cycle = k + 1;
    const std::uint64_t sync_us = 1000ull * cycle;
    g_receiver.begin_cycle(cycle, sync_us);
    for (int j = 0; j < kJoints; ++j) {
      A::Signal tau_m = g[j];
      if (k >= kPushCycle && j == kPushedJoint) tau_m = A::sub(g[j], kPush, status);
      can::CanFrame position = can::encode_position(j, cycle, {kPose[j], 0}, kModuleAddress[j]);
      can::CanFrame torque = can::encode_torque(j, cycle, {0, to_q7(tau_m), 0}, kModuleAddress[j]);
      position.timestamp_us = sync_us + 100 + 20 * static_cast<std::uint64_t>(j);
      torque.timestamp_us = position.timestamp_us + 10;
      g_receiver.accept(position);
      g_receiver.accept(torque);
    }
    can::JointSample sample;
    const std::uint32_t fault = g_receiver.end_cycle(sample);
    hal_fault = hal_fault || fault != 0;
    can::fill_input<A, kJoints>(sample, fault, in);
    const auto& out = g_detector.step(in);
    if (out.collision && k < kPushCycle) false_alarm = true;
  }
  const auto& out = g_detector.output();
  say("arm3 on ");
  say(tauguard::hal::mps2::kCoreName);
  say(": ");
  if (!out.detected) {
    say("no collision detected\n");
    return 1;
  }
  say("collision at cycle ");
  say_number(out.first_detection_cycle);
  say(" on joint ");
  say_number(static_cast<std::uint32_t>(out.first_candidate_joint + 1));
  say(" (push at cycle ");
  say_number(kPushCycle);
  say(")\n");
  const bool ok = !false_alarm && !hal_fault && !status.saturated && out.latched_faults == 0 &&
                  out.first_detection_cycle >= kPushCycle && out.first_detection_cycle <= kLatestDetection &&
                  out.first_candidate_joint == kPushedJoint;
  say(ok ? "PASS\n" : "FAIL\n");
  return ok ? 0 : 1;
}

extern "C" [[noreturn]] void tauguard_on_exit(int code) { sh::exit(code); }

extern "C" [[noreturn]] void tauguard_on_fault(unsigned exception_number) {
  say("fault: exception ");
  say_number(exception_number);
  say("\n");
  sh::exit(3);
}
