// The reset handler: what has to happen between the core leaving reset (SP loaded from the
// vector table) and main(): copy .data's initial values from CODE to RAM, zero .bss, enable
// the FPU where the ABI uses it, run the static constructors, call main. Then hand main's
// return code to tauguard_on_exit().
#include <cstddef>
#include <cstdint>

#include "tauguard/toolchain/mcu/startup/startup.hpp"

extern "C" {
// Defined by toolchain/mcu/linker/cortex_m_sections.ld.
extern std::uint32_t __data_load__, __data_start__, __data_end__;
extern std::uint32_t __bss_start__, __bss_end__;
extern void (*__init_array_start__[])();
extern void (*__init_array_end__[])();
// The application's main, under another name: C++ forbids calling main() itself, and the
// reset handler is where a hosted program's crt0 would call it.
int tauguard_application_main() __asm__("main");
}

namespace {

// Word loops written out, volatile, so that the compiler cannot turn them into calls to
// memcpy/memset before .data and .bss exist (those are safe today, but that is a property
// of newlib, not of this file).
void copy_data() {
  const volatile std::uint32_t* src = &__data_load__;
  for (volatile std::uint32_t* dst = &__data_start__; dst < &__data_end__;) *dst++ = *src++;
}

void zero_bss() {
  for (volatile std::uint32_t* dst = &__bss_start__; dst < &__bss_end__;) *dst++ = 0;
}

// With a hard-float ABI the compiler may use the FPU's registers anywhere (argument
// passing, spills), and the FPU is off at reset: grant full access to coprocessors 10 and
// 11 in CPACR (0xE000ED88, ARMv7-M ARM B3.2.20), then synchronise so that the next
// instruction sees it.
void enable_fpu() {
#if defined(__ARM_FP)
  auto* const cpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  *cpacr = *cpacr | (0xFu << 20);
  __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
}

void run_constructors() {
  for (auto* f = __init_array_start__; f < __init_array_end__; ++f) (*f)();
}

}  // namespace

extern "C" [[noreturn]] void tauguard_reset_handler() {
  copy_data();
  zero_bss();
  enable_fpu();
  run_constructors();
  tauguard_on_exit(tauguard_application_main());
}

// The active exception number is the low 9 bits of IPSR (ARMv7-M ARM B1.4.2).
extern "C" [[noreturn]] void tauguard_unexpected_exception() {
  std::uint32_t ipsr = 0;
  __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
  tauguard_on_fault(ipsr & 0x1FFu);
}

extern "C" [[gnu::weak, noreturn]] void tauguard_on_exit(int) {
  for (;;) __asm__ volatile("wfi");
}

extern "C" [[gnu::weak, noreturn]] void tauguard_on_fault(unsigned) {
  for (;;) __asm__ volatile("wfi");
}
