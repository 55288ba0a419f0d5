// A memory-mapped 32-bit register: volatile, so that every access in the source is one
// access on the bus, in program order.
#pragma once

#include <cstdint>

namespace tauguard::hal::mps2 {

inline volatile std::uint32_t& reg(std::uintptr_t base, std::uintptr_t offset) {
  return *reinterpret_cast<volatile std::uint32_t*>(base + offset);
}

}  // namespace tauguard::hal::mps2
