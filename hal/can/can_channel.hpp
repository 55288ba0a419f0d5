// A CAN channel as the protocol layers see it: non-blocking send and receive of CanFrame.
// Backends: hal/socketcan/ (Linux raw CAN socket) and hal/inprocess_can/ (the simulated bus).
// receive() returns false when nothing is waiting; error frames come out of receive() like
// data frames, with CanFrame::error set.
#pragma once

#include <concepts>

#include "tauguard/hal/can/can_frame.hpp"

namespace tauguard::hal::can {

template <class C>
concept CanChannel = requires(C& channel, const CanFrame& out, CanFrame& in) {
  { channel.send(out) } -> std::same_as<bool>;   // false: not accepted (queue full, bus-off)
  { channel.receive(in) } -> std::same_as<bool>; // false: nothing waiting
};

}  // namespace tauguard::hal::can
