// The CMSDK APB UART (Arm Cortex-M System Design Kit Technical Reference Manual, DDI0479,
// "UART"), polled: a hal::SerialPort. QEMU connects UART 0 to its first -serial backend.
#pragma once

#include <cstdint>

#include "tauguard/hal/interfaces/serial_port.hpp"
#include "tauguard/hal/mps2/board.hpp"

namespace tauguard::hal::mps2 {

class CmsdkUart {
 public:
  explicit constexpr CmsdkUart(std::uintptr_t base) : base_(base) {}
  // Sets the baud divisor (SYSCLK / baud, at least 16 by the TRM) and enables TX and RX.
  void init(std::uint32_t baud);
  void write(std::uint8_t byte);
  bool try_read(std::uint8_t& byte);

 private:
  std::uintptr_t base_;
};
static_assert(SerialPort<CmsdkUart>);

}  // namespace tauguard::hal::mps2
