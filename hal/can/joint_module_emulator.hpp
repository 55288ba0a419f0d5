// Emulated joint modules for host_sim and the tests: each answers the co-processor's sync
// with its position and torque frames (protocol.hpp), from the measurement the simulated
// robot last set, and follows the stop broadcast of the cycle whose sync it last accepted. A module checks what it receives the way
// the real one would: a sync or stop with a bad CRC, counter or length is dropped (the
// co-processor then sees the module's frames missing, a timeout).
//
// Host code (it quantizes doubles); the MCU side of the protocol is protocol.* and
// cycle_receiver.*.
#pragma once

#include <array>
#include <cstdint>
#include <utility>

#include "tauguard/hal/can/can_channel.hpp"
#include "tauguard/hal/can/protocol.hpp"

namespace tauguard::hal::can {

// Round to nearest and saturate into the frame's raw formats.
std::int32_t position_to_raw(double rad);
std::int16_t torque_to_raw(double newton_metre);

struct ModuleMeasurement {
  double q = 0;      // rad
  double tau_s = 0;  // N m, joint torque sensor
  double tau_m = 0;  // N m, motor torque (link side)
  std::uint8_t status = 0;
};

class JointModuleEmulator {
 public:
  JointModuleEmulator(int joint, std::uint16_t own_address, std::uint16_t coprocessor_address)
      : joint_(joint), own_(own_address), coprocessor_(coprocessor_address) {}

  void set_measurement(const ModuleMeasurement& m) { m_ = m; }
  int joint() const { return joint_; }

  // One received frame. A valid sync: writes the module's two frames to `reply` and
  // returns 2. A valid stop: records it and returns 0. Anything else: 0.
  int on_frame(const CanFrame& frame, CanFrame reply[2]);

  // The module's own watchdog: with no valid sync or stop frame for `timeout_us`, it stops
  // on its own (latched until a valid stop frame releases it). 0 (the default): off.
  void set_watchdog(std::uint64_t timeout_us) { watchdog_us_ = timeout_us; }
  // Called with the module's clock; returns whether the module is stopped now.
  bool check_watchdog(std::uint64_t now_us) {
    if (watchdog_us_ != 0 && now_us > last_valid_us_ + watchdog_us_) {
      self_stopped_ = true;
      sync_valid_ = false;  // only a stop after a fresh sync can release it
    }
    return stop_commanded();
  }

  bool stop_commanded() const { return stop_ || self_stopped_; }
  bool watchdog_stopped() const { return self_stopped_; }
  const StopData& last_stop() const { return last_stop_; }
  std::uint32_t rejected_frames() const { return rejected_; }

 private:
  int joint_;
  std::uint16_t own_, coprocessor_;
  ModuleMeasurement m_{};
  bool stop_ = false;
  bool self_stopped_ = false;
  bool sync_valid_ = false;      // a valid sync was accepted (since the last watchdog expiry)
  std::uint32_t sync_cycle_ = 0; // its cycle: stop frames must carry its counter
  std::uint64_t watchdog_us_ = 0, last_valid_us_ = 0;
  StopData last_stop_{};
  std::uint32_t rejected_ = 0;
};

// All modules of one arm on one channel: poll() answers every frame the channel holds.
template <CanChannel Channel, int N>
class JointModuleBank {
 public:
  JointModuleBank(Channel& channel, const std::uint16_t (&addresses)[N], std::uint16_t coprocessor_address)
      : channel_(channel), modules_{make(addresses, coprocessor_address, std::make_integer_sequence<int, N>{})} {}

  JointModuleEmulator& module(int j) { return modules_[j]; }

  // Returns the number of frames sent.
  int poll() {
    int sent = 0;
    CanFrame in;
    while (channel_.receive(in)) {
      for (JointModuleEmulator& m : modules_) {
        CanFrame reply[2];
        const int n = m.on_frame(in, reply);
        for (int i = 0; i < n; ++i) sent += channel_.send(reply[i]) ? 1 : 0;
      }
    }
    return sent;
  }

 private:
  template <int... J>
  static std::array<JointModuleEmulator, N> make(const std::uint16_t (&a)[N], std::uint16_t cp,
                                                 std::integer_sequence<int, J...>) {
    return {JointModuleEmulator(J, a[J], cp)...};
  }

  Channel& channel_;
  std::array<JointModuleEmulator, N> modules_;
};

}  // namespace tauguard::hal::can
