// The safety layer's CRC (hal/can/crc16.hpp), checked independently of its table: a bitwise
// long division written here, the CRC catalogue's check value for CRC-16/EN-13757 (the
// CRC of "123456789" is 0xC2B7), and the Hamming distance at the protected length,
// computed here by searching for the lightest undetected error pattern.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "tauguard/hal/can/crc16.hpp"

namespace tauguard::hal::can {
namespace {

// Bit by bit, MSB first: the definition the table must reproduce.
std::uint16_t crc_bitwise(const std::vector<std::uint8_t>& bytes) {
  std::uint32_t reg = kCrcInit;
  for (std::uint8_t b : bytes) {
    for (int i = 7; i >= 0; --i) {
      const bool in = (b >> i) & 1;
      const bool top = (reg >> 15) & 1;
      reg = (reg << 1) & 0xFFFF;
      if (in != top) reg ^= 0x3D65;  // the generator, written out here on purpose
    }
  }
  return static_cast<std::uint16_t>(reg ^ 0xFFFF);
}

TEST(CanCrc, CatalogueCheckValue) {
  const char* text = "123456789";
  const std::uint16_t crc = crc16(reinterpret_cast<const std::uint8_t*>(text), 9);
  EXPECT_EQ(crc, 0xC2B7);
}

TEST(CanCrc, TableMatchesBitwiseOnRandomMessages) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::uint8_t> m(1 + rng() % 12);
    for (auto& b : m) b = static_cast<std::uint8_t>(rng());
    ASSERT_EQ(crc16(m.data(), m.size()), crc_bitwise(m)) << "message length " << m.size();
  }
}

TEST(CanCrc, IncrementalEqualsWhole) {
  const std::uint8_t m[10] = {0x01, 0x80, 0x12, 0x34, 1, 2, 3, 4, 5, 6};
  std::uint16_t reg = crc16_update(kCrcInit, m, 4);
  reg = crc16_update(reg, m + 4, 6);
  EXPECT_EQ(crc16_finish(reg), crc16(m, 10));
}

// Hamming distance of the code (data bits + 16 CRC bits): the smallest number of bit flips
// that the CRC does not detect, searched up to 6 (returns 7 for "more than 6"). An error
// pattern is undetected when the XOR of its positions' syndromes x^k mod G is zero
// (the CRC is linear; init and final XOR cancel). Meet in the middle: weights 2..6 as
// single/pair/triple syndromes compared through a table of all 2^16 syndromes. Lower
// weights are excluded first, so two different subsets with one syndrome always make a
// real codeword of the weight tested.
int hamming_distance(int data_bits) {
  const int n = data_bits + 16;
  std::vector<std::uint16_t> s(n);
  std::uint32_t r = 1;
  for (int k = 0; k < n; ++k) {
    s[k] = static_cast<std::uint16_t>(r);
    r <<= 1;
    if (r & 0x10000) r ^= 0x13D65;
  }
  std::vector<std::uint32_t> singles(65536, 0), pairs(65536, 0);
  for (int i = 0; i < n; ++i) ++singles[s[i]];
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) ++pairs[s[i] ^ s[j]];
  // weight 2: two positions with one syndrome
  for (auto c : singles)
    if (c >= 2) return 2;
  // weight 3: a pair's XOR equals a single
  for (int i = 0; i < 65536; ++i)
    if (pairs[i] && singles[i]) return 3;
  // weight 4: two different pairs with one XOR
  for (auto c : pairs)
    if (c >= 2) return 4;
  // weights 5 and 6: triples against pairs and against each other
  std::vector<std::uint32_t> triples(65536, 0);
  bool five = false;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        const std::uint16_t t = s[i] ^ s[j] ^ s[k];
        if (pairs[t]) five = true;
        ++triples[t];
      }
  if (five) return 5;
  for (auto c : triples)
    if (c >= 2) return 6;
  return 7;
}

// The protocol protects 80 bits: identifier (16) + safety address (16) + 6 data bytes (48).
TEST(CanCrc, HammingDistanceSixAtTheProtectedLength) { EXPECT_EQ(hamming_distance(80), 6); }

// Koopman's table of good HD=6 polynomials: 0x9EB2 (= 0x3D65 here) keeps HD=6 up to 135
// data bits; one bit longer it does not. Both ends checked.
TEST(CanCrc, HammingDistanceSixEndsAt135Bits) {
  EXPECT_EQ(hamming_distance(135), 6);
  EXPECT_LT(hamming_distance(136), 6);
}

TEST(CanCrc, AnyOddWeightErrorIsDetected) {
  // 0x3D65 + x^16 has an even number of terms, so it has the factor (x+1): every error with
  // an odd number of flipped bits is detected, at any length.
  int terms = 1;
  for (int b = 0; b < 16; ++b) terms += (kCrcPolynomial >> b) & 1;
  EXPECT_EQ(terms % 2, 0);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<std::uint8_t> m(10);
    for (auto& b : m) b = static_cast<std::uint8_t>(rng());
    const std::uint16_t good = crc16(m.data(), m.size());
    std::vector<std::uint8_t> bad = m;
    const int flips = 1 + 2 * static_cast<int>(rng() % 10);  // odd
    std::vector<int> used;
    while (static_cast<int>(used.size()) < flips) {
      const int bit = static_cast<int>(rng() % 80);
      bool dup = false;
      for (int u : used) dup |= u == bit;
      if (dup) continue;
      used.push_back(bit);
      bad[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    }
    ASSERT_NE(crc16(bad.data(), bad.size()), good) << "flips " << flips;
  }
}

}  // namespace
}  // namespace tauguard::hal::can
