# Common part of the Cortex-M toolchain files (cortex-m3.cmake, cortex-m4f.cmake,
# cortex-m7.cmake): Debian 12's gcc-arm-none-eabi 12 with newlib. The core file sets
# TAUGUARD_MCU_CPU_FLAGS and TAUGUARD_MCU_BOARD, then includes this one.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
find_program(CMAKE_NM arm-none-eabi-nm REQUIRED)
find_program(CMAKE_OBJCOPY arm-none-eabi-objcopy REQUIRED)
find_program(TAUGUARD_MCU_SIZE arm-none-eabi-size REQUIRED)

# CMake's compiler checks link an executable; without our startup code and linker script
# that cannot work on bare metal, so they build a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Every translation unit gets the core's flags (they also select newlib's and libgcc's
# multilib at link time). The firmware subset: no exceptions, no RTTI, no thread-safe
# statics (no guard calls into libstdc++); sections per function so that --gc-sections
# keeps only what is reached.
set(_tauguard_mcu_common "${TAUGUARD_MCU_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-common")
set(CMAKE_C_FLAGS_INIT "${_tauguard_mcu_common}")
set(CMAKE_ASM_FLAGS_INIT "${_tauguard_mcu_common}")
set(CMAKE_CXX_FLAGS_INIT "${_tauguard_mcu_common} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
# Our own reset handler replaces crt0 (-nostartfiles); newlib's libc and libgcc stay for
# memcpy/memset and the 64-bit integer division helpers.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${TAUGUARD_MCU_CPU_FLAGS} -nostartfiles -Wl,--gc-sections")

# Find headers and libraries of the target only in the cross toolchain's sysroot.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
