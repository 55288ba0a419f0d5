// The CMSDK APB timer (Arm Cortex-M System Design Kit TRM, DDI0479, "Timer") as a
// free-running hal::TickTimer: a 32-bit down-counter at SYSCLK (25 MHz) reloaded with
// 0xFFFFFFFF, read inverted so that it counts up. Under QEMU with -icount shift=N every
// instruction lasts 2^N ns of virtual time, so instructions = ticks * 40 / 2^N
// (docs/mcu.md, ../shared/design/ARCHITECTURE.md).
#pragma once

#include <cstdint>

#include "tauguard/hal/interfaces/tick_timer.hpp"
#include "tauguard/hal/mps2/board.hpp"

namespace tauguard::hal::mps2 {

class CmsdkTimer {
 public:
  static constexpr std::uint32_t kTicksPerSecond = kSysclkHz;
  explicit constexpr CmsdkTimer(std::uintptr_t base) : base_(base) {}
  void start();
  std::uint32_t now() const;

 private:
  std::uintptr_t base_;
};
static_assert(TickTimer<CmsdkTimer>);

}  // namespace tauguard::hal::mps2
