# Cortex-M3 (ARMv7-M, no FPU) on the QEMU board mps2-an385: the firmware is integer-only, so
# it must run on a core without floating point. Soft-float ABI (newlib's v7-m/nofp multilib).
set(TAUGUARD_MCU_CPU_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
set(TAUGUARD_MCU_BOARD mps2-an385)
set(TAUGUARD_MCU_CORE cortex-m3)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-gcc.cmake)
