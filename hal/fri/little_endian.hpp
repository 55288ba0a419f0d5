// Explicit little-endian (de)serialisation of the FRI's field types, byte by byte, so the
// codec is independent of the host's byte order and never reinterprets a struct over the
// wire bytes (alignment, padding and strict aliasing would all be the compiler's choice).
#pragma once

#include <bit>
#include <cstdint>

namespace tauguard::fri {

inline std::uint16_t load_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::uint32_t load_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
inline std::int32_t load_i32(const std::uint8_t* p) { return static_cast<std::int32_t>(load_u32(p)); }
// IEEE-754 single precision: the bit pattern as a u32, then bit_cast (well defined).
inline float load_f32(const std::uint8_t* p) { return std::bit_cast<float>(load_u32(p)); }

inline void store_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFFu);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void store_u32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu);
}
inline void store_i32(std::uint8_t* p, std::int32_t v) { store_u32(p, static_cast<std::uint32_t>(v)); }
inline void store_f32(std::uint8_t* p, float v) { store_u32(p, std::bit_cast<std::uint32_t>(v)); }

}  // namespace tauguard::fri
