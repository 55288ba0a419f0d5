// The joint bus: delivers one joint sample per control cycle into the detector's Input
// (firmware/detector/io.hpp), together with the fault code of the bus's own checks (CRC,
// sequence, timeout, ...) for Input::hal_fault. A backend (hal/can/can_joint_bus.hpp)
// satisfies the concept, which a static_assert beside it checks; no cycle loop takes it as
// a template parameter yet (issue 30: the safety cycle).
//
// read() fills every field of `in` that the bus measures (sequence, q, tau_m, tau_s) and
// in.hal_fault, and returns the same fault code. A non-zero code means the bus could not
// deliver a checked sample this cycle: the fields then hold the last good sample, with its
// sequence unchanged, so that no unchecked value ever reaches the detector.
#pragma once

#include <concepts>
#include <cstdint>

namespace tauguard::hal {

template <class B, class InputT>
concept JointBus = requires(B& bus, InputT& in) {
  { bus.read(in) } -> std::same_as<std::uint32_t>;
  { in.hal_fault } -> std::convertible_to<std::uint32_t>;
  { in.sequence } -> std::convertible_to<std::uint32_t>;
};

}  // namespace tauguard::hal
