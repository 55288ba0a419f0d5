# Cortex-M7 (ARMv7E-M, double-precision FPU as QEMU's cortex-m7 models it) on the QEMU board
# mps2-an500. Hard-float ABI (newlib's v7e-m+dp/hard multilib).
set(TAUGUARD_MCU_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfloat-abi=hard -mfpu=fpv5-d16")
set(TAUGUARD_MCU_BOARD mps2-an500)
set(TAUGUARD_MCU_CORE cortex-m7)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-gcc.cmake)
