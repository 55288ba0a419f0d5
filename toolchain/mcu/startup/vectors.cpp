// The ARMv7-M exception vector table (ARMv7-M Architecture Reference Manual, B1.5.2 and
// B1.5.3): word 0 is the initial main stack pointer, word 1 the reset handler, words 2 to 15
// the system exceptions, then the external interrupts. The mps2 boards (AN385, AN386,
// AN500) wire 32 interrupt lines to the NVIC (UARTs, timers, ethernet); none is enabled by
// this firmware, so every one goes to the fault handler: an unexpected exception stops the
// image loudly instead of returning into undefined state.
#include <cstdint>

#include "tauguard/toolchain/mcu/startup/startup.hpp"

namespace tauguard::startup {

using Handler = void (*)();

constexpr int kSystemVectors = 15;     // reset .. SysTick (exception numbers 1 to 15)
constexpr int kExternalInterrupts = 32;  // the mps2 FPGA images' NVIC lines

struct VectorTable {
  const void* initial_stack_pointer;
  Handler system[kSystemVectors];
  Handler external[kExternalInterrupts];
};

// The fault handler for every slot but reset; index 0 of `system` is exception 1 (reset).
constexpr VectorTable make_table() {
  VectorTable t{&__stack_top__, {}, {}};
  for (Handler& h : t.system) h = tauguard_unexpected_exception;
  for (Handler& h : t.external) h = tauguard_unexpected_exception;
  t.system[0] = tauguard_reset_handler;
  // Exceptions 7 to 10 and 13 are reserved: zero, as the architecture asks.
  constexpr int kReserved[] = {7, 8, 9, 10, 13};
  for (int reserved : kReserved) t.system[reserved - 1] = nullptr;
  return t;
}

}  // namespace tauguard::startup

// Placed at the start of CODE by toolchain/mcu/linker/cortex_m_sections.ld (.vectors).
extern "C" [[gnu::section(".vectors"), gnu::used]] constinit const tauguard::startup::VectorTable
    tauguard_vector_table = tauguard::startup::make_table();
