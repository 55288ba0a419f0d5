// The parts of the V2M-MPS2 FPGA images AN385 (Cortex-M3), AN386 (Cortex-M4) and AN500
// (Cortex-M7) that the board port uses. The three images share this APB peripheral map (ARM
// Application Notes AN385, AN386, AN500, "Memory map" sections; QEMU 7.2 `info mtree`, see
// docs/mcu.md): CMSDK timer 0 at 0x40000000, timer 1 at 0x40001000, UART 0 at 0x40004000,
// all clocked by the 25 MHz SYSCLK (the images' "Clocks" sections; QEMU's SYSCLK_FRQ).
#pragma once

#include <cstdint>

namespace tauguard::hal::mps2 {

inline constexpr std::uintptr_t kTimer0Base = 0x40000000u;
inline constexpr std::uintptr_t kTimer1Base = 0x40001000u;
inline constexpr std::uintptr_t kUart0Base = 0x40004000u;
inline constexpr std::uint32_t kSysclkHz = 25000000u;

// The board and core this image was built for (the toolchain file sets the macros).
#if defined(TAUGUARD_MCU_BOARD_NAME) && defined(TAUGUARD_MCU_CORE_NAME)
inline constexpr const char* kBoardName = TAUGUARD_MCU_BOARD_NAME;
inline constexpr const char* kCoreName = TAUGUARD_MCU_CORE_NAME;
#else
#error "build the mps2 board port with TAUGUARD_MCU_BOARD_NAME and TAUGUARD_MCU_CORE_NAME (toolchain/mcu)"
#endif

}  // namespace tauguard::hal::mps2
