#include "tauguard/hal/mps2/cmsdk_uart.hpp"

#include "tauguard/hal/mps2/mmio.hpp"

namespace tauguard::hal::mps2 {
namespace {
// Register offsets and bits, TRM DDI0479 "APB UART".
constexpr std::uintptr_t kData = 0x00, kState = 0x04, kCtrl = 0x08, kBaudDiv = 0x10;
constexpr std::uint32_t kStateTxFull = 1u << 0, kStateRxFull = 1u << 1;
constexpr std::uint32_t kCtrlTxEnable = 1u << 0, kCtrlRxEnable = 1u << 1;
constexpr std::uint32_t kMinBaudDiv = 16;
}  // namespace

void CmsdkUart::init(std::uint32_t baud) {
  std::uint32_t div = baud == 0 ? kMinBaudDiv : kSysclkHz / baud;
  if (div < kMinBaudDiv) div = kMinBaudDiv;
  reg(base_, kCtrl) = 0;
  reg(base_, kBaudDiv) = div;
  reg(base_, kCtrl) = kCtrlTxEnable | kCtrlRxEnable;
}

void CmsdkUart::write(std::uint8_t byte) {
  while ((reg(base_, kState) & kStateTxFull) != 0) {
  }
  reg(base_, kData) = byte;
}

bool CmsdkUart::try_read(std::uint8_t& byte) {
  if ((reg(base_, kState) & kStateRxFull) == 0) return false;
  byte = static_cast<std::uint8_t>(reg(base_, kData) & 0xFFu);
  return true;
}

}  // namespace tauguard::hal::mps2
