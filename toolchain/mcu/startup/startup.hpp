// What the startup code (reset.cpp, vectors.cpp) and the linker script share, and the two
// hooks an application may define: where main's return code and an unexpected exception go
// (a board port reports them, e.g. by semihosting; without one the core waits forever).
#pragma once

extern "C" {
// Defined by toolchain/mcu/linker/cortex_m_sections.ld.
extern unsigned char __stack_limit__, __stack_top__;

[[noreturn]] void tauguard_reset_handler();
// Every exception but reset (faults, NMI, interrupts): calls tauguard_on_fault().
[[noreturn]] void tauguard_unexpected_exception();

// Weak defaults in reset.cpp (wait forever); an application overrides them.
[[noreturn]] void tauguard_on_exit(int code);
[[noreturn]] void tauguard_on_fault(unsigned exception_number);
}
