// A monotonic clock in microseconds: the cycle schedule, the bus deadlines and the frame
// time stamps (a hardware timer on a board, CLOCK_MONOTONIC on Linux, simulated time in
// host_sim). 64 bits: it does not wrap in the life of a machine. Unlike TickTimer (which
// measures how long code takes), it is the time base that different parts agree on.
#pragma once

#include <concepts>
#include <cstdint>

namespace tauguard::hal {

template <class C>
concept Clock = requires(const C& clock) {
  { clock.now_us() } -> std::same_as<std::uint64_t>;
};

}  // namespace tauguard::hal
