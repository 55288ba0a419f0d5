# Cortex-M4F (ARMv7E-M, single-precision FPU) on the QEMU board mps2-an386. Hard-float ABI
# (newlib's v7e-m+fp/hard multilib); the reset handler enables the FPU (toolchain/mcu/startup).
set(TAUGUARD_MCU_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(TAUGUARD_MCU_BOARD mps2-an386)
set(TAUGUARD_MCU_CORE cortex-m4f)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-gcc.cmake)
