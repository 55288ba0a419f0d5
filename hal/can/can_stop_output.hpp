// The safe output on the CAN joint bus (hal/interfaces/safe_output.hpp): the stop
// broadcast. The state is sent every cycle (broadcast()), so that a module which stops
// hearing it within its own timeout brakes on its own; assert_stop() also sends at once,
// without waiting for the cycle.
#pragma once

#include <cstdint>

#include "tauguard/hal/can/can_channel.hpp"
#include "tauguard/hal/can/protocol.hpp"
#include "tauguard/hal/interfaces/safe_output.hpp"

namespace tauguard::hal::can {

// The stop frame's data for a state and reason (fault: detector bits 0..7, HAL class bits 8..23).
inline StopData stop_data(bool asserted, const StopReason& reason) {
  StopData d;
  if (asserted) {
    d.flags = static_cast<std::uint8_t>(kStopAsserted | (reason.collision ? kStopCollision : 0) |
                                        (reason.fault != 0 ? kStopFault : 0));
    d.link = reason.colliding_link >= 0 ? static_cast<std::uint8_t>(reason.colliding_link) : kNoLink;
    d.fault = (reason.fault & 0xFFu) | ((reason.hal_fault & 0xFFFFu) << 8);
  }
  return d;
}

template <CanChannel Channel>
class CanStopOutput {
 public:
  CanStopOutput(Channel& channel, std::uint16_t own_address) : channel_(channel), own_address_(own_address) {}

  void assert_stop(const StopReason& reason) {
    const bool was = asserted_;
    asserted_ = true;
    reason_ = reason;
    if (!was) send();
  }
  void release_stop() {
    asserted_ = false;
    reason_ = {};
  }
  bool stop_asserted() const { return asserted_; }

  // At the start of every cycle (after its sync): the counter the stop frames carry, which
  // the modules check against the sync they answered.
  void set_cycle(std::uint32_t cycle) { cycle_ = cycle; }

  // Once per cycle, after the detector's step: the current state under this cycle's counter.
  bool broadcast(std::uint32_t cycle) {
    cycle_ = cycle;
    return send();
  }
  std::uint32_t send_failures() const { return send_failures_; }

 private:
  bool send() {
    const bool ok = channel_.send(encode_stop(cycle_, stop_data(asserted_, reason_), own_address_));
    if (!ok) ++send_failures_;
    return ok;
  }

  Channel& channel_;
  std::uint16_t own_address_;
  bool asserted_ = false;
  StopReason reason_{};
  std::uint32_t cycle_ = 0;
  std::uint32_t send_failures_ = 0;
};

}  // namespace tauguard::hal::can
