#include "tauguard/hal/mps2/cmsdk_timer.hpp"

#include "tauguard/hal/mps2/mmio.hpp"

namespace tauguard::hal::mps2 {
namespace {
// Register offsets and bits, TRM DDI0479 "APB timer".
constexpr std::uintptr_t kCtrl = 0x00, kValue = 0x04, kReload = 0x08, kIntClear = 0x0C;
constexpr std::uint32_t kCtrlEnable = 1u << 0;  // count on PCLK, no external input, no interrupt
}  // namespace

void CmsdkTimer::start() {
  reg(base_, kCtrl) = 0;
  reg(base_, kReload) = 0xFFFFFFFFu;
  reg(base_, kValue) = 0xFFFFFFFFu;
  reg(base_, kIntClear) = 1;
  reg(base_, kCtrl) = kCtrlEnable;
}

std::uint32_t CmsdkTimer::now() const { return ~reg(base_, kValue); }

}  // namespace tauguard::hal::mps2
