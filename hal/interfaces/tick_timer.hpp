// A free-running tick counter for measuring how long code takes (the detector's step, a
// bus transfer). A backend satisfies the concept; elapsed() is wrap-safe for intervals
// shorter than one counter period.
#pragma once

#include <concepts>
#include <cstdint>

namespace tauguard::hal {

template <class T>
concept TickTimer = requires(T& timer, const T& ct) {
  { timer.start() } -> std::same_as<void>;     // begins counting from an arbitrary value
  { ct.now() } -> std::same_as<std::uint32_t>; // ticks, counting up, modulo 2^32
  { T::kTicksPerSecond } -> std::convertible_to<std::uint32_t>;
};

// Ticks from `earlier` to `later`, modulo 2^32.
constexpr std::uint32_t elapsed(std::uint32_t earlier, std::uint32_t later) { return later - earlier; }

}  // namespace tauguard::hal
