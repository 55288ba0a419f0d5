// Simulated time for the in-process bus and host_sim: a Clock (hal/interfaces/clock.hpp)
// that moves only when the simulation advances it.
#pragma once

#include <cstdint>

namespace tauguard::hal::inprocess {

class SimClock {
 public:
  std::uint64_t now_us() const { return now_us_; }
  void advance_us(std::uint64_t dt) { now_us_ += dt; }
  void set_us(std::uint64_t t) { now_us_ = t; }

 private:
  std::uint64_t now_us_ = 0;
};

}  // namespace tauguard::hal::inprocess
