// The safety layer's CRC (docs/can-protocol.md, "CRC"): CRC-16 with the generator
// polynomial 0x3D65 (x^16+x^13+x^12+x^11+x^10+x^8+x^6+x^5+x^2+1; Koopman notation 0x9EB2),
// MSB first, initial value 0x0000, final XOR 0xFFFF (the parameters that the CRC catalogue
// calls CRC-16/EN-13757). Koopman's table of good HD=6 polynomials gives this polynomial
// Hamming distance 6 for data words up to 135 bits; the safety layer protects 80 bits.
// tests/hal/test_can_crc.cpp checks both the catalogue's check value and the Hamming
// distance at 80 bits independently.
//
// Table-driven, one byte per step; the table is built at compile time (256 x 2 bytes in
// flash on the MCU).
#pragma once

#include <cstddef>
#include <cstdint>

namespace tauguard::hal::can {

inline constexpr std::uint16_t kCrcPolynomial = 0x3D65;
inline constexpr std::uint16_t kCrcInit = 0x0000;
inline constexpr std::uint16_t kCrcXorOut = 0xFFFF;

struct CrcTable {
  std::uint16_t entry[256] = {};
};

constexpr CrcTable make_crc_table() {
  CrcTable t;
  for (int b = 0; b < 256; ++b) {
    std::uint16_t r = static_cast<std::uint16_t>(b << 8);
    for (int i = 0; i < 8; ++i) {
      r = (r & 0x8000u) ? static_cast<std::uint16_t>((r << 1) ^ kCrcPolynomial) : static_cast<std::uint16_t>(r << 1);
    }
    t.entry[b] = r;
  }
  return t;
}

inline constexpr CrcTable kCrcTable = make_crc_table();

// Feeds `n` bytes into a running register (start with kCrcInit).
constexpr std::uint16_t crc16_update(std::uint16_t reg, const std::uint8_t* bytes, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    reg = static_cast<std::uint16_t>((reg << 8) ^ kCrcTable.entry[((reg >> 8) ^ bytes[i]) & 0xFFu]);
  }
  return reg;
}

constexpr std::uint16_t crc16_finish(std::uint16_t reg) { return static_cast<std::uint16_t>(reg ^ kCrcXorOut); }

constexpr std::uint16_t crc16(const std::uint8_t* bytes, std::size_t n) {
  return crc16_finish(crc16_update(kCrcInit, bytes, n));
}

}  // namespace tauguard::hal::can
