// The safe output: the stop the detector asserts on a collision or a latched fault (a relay
// or STO line on a board, the stop broadcast on the CAN joint bus, a KRL flag over FRI).
// assert_stop() must take effect at once and is idempotent; release_stop() is only called
// after an effective reset of the detector. The reason travels with the stop where the
// backend can carry it (the CAN stop broadcast does), and is ignored where it cannot.
#pragma once

#include <concepts>
#include <cstdint>

namespace tauguard::hal {

struct StopReason {
  bool collision = false;          // a collision was detected (else: a fault)
  std::int8_t colliding_link = -1; // 0-based, -1 if unknown or no collision
  std::uint32_t fault = 0;         // detector fault bits (Output::latched_faults)
  std::uint32_t hal_fault = 0;     // the bus's fault code (Output::hal_fault)
};

template <class O>
concept SafeOutput = requires(O& out, const O& cout, const StopReason& reason) {
  { out.assert_stop(reason) } -> std::same_as<void>;
  { out.release_stop() } -> std::same_as<void>;
  { cout.stop_asserted() } -> std::same_as<bool>;
};

}  // namespace tauguard::hal
