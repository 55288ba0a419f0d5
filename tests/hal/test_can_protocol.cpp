// The frame layouts of docs/can-protocol.md, byte by byte, and the safety layer's CRC
// input (identifier, safety address, data bytes 0..5), recomputed here from the document's
// definition rather than through seal().
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "tauguard/hal/can/crc16.hpp"
#include "tauguard/hal/can/protocol.hpp"

namespace tauguard::hal::can {
namespace {

constexpr std::uint16_t kAddr = 0xA55A;

std::uint16_t crc_by_document(const CanFrame& f, std::uint16_t address) {
  std::vector<std::uint8_t> in = {static_cast<std::uint8_t>(f.id >> 8), static_cast<std::uint8_t>(f.id),
                                  static_cast<std::uint8_t>(address >> 8), static_cast<std::uint8_t>(address)};
  for (int i = 0; i < 6; ++i) in.push_back(f.data[i]);
  return crc16(in.data(), in.size());
}

std::uint16_t crc_in_frame(const CanFrame& f) { return static_cast<std::uint16_t>((f.data[6] << 8) | f.data[7]); }

TEST(CanProtocol, PositionFrameLayout) {
  const CanFrame f = encode_position(3, 0x1234567u, {-0x12345678, kStatusBrakeReleased}, kAddr);
  EXPECT_EQ(f.id, 0x103);
  EXPECT_EQ(f.dlc, 8);
  // -0x12345678 = 0xEDCBA988, little-endian
  EXPECT_EQ(f.data[0], 0x88);
  EXPECT_EQ(f.data[1], 0xA9);
  EXPECT_EQ(f.data[2], 0xCB);
  EXPECT_EQ(f.data[3], 0xED);
  EXPECT_EQ(f.data[4], kStatusBrakeReleased);
  EXPECT_EQ(f.data[5], 0x67);  // the cycle's low byte
  EXPECT_EQ(crc_in_frame(f), crc_by_document(f, kAddr));
  const PositionData d = decode_position(f);
  EXPECT_EQ(d.q, -0x12345678);
  EXPECT_EQ(d.status, kStatusBrakeReleased);
}

TEST(CanProtocol, TorqueFrameLayout) {
  const CanFrame f = encode_torque(6, 255, {-2, 0x1234, 0}, kAddr);
  EXPECT_EQ(f.id, 0x186);
  EXPECT_EQ(f.data[0], 0xFE);
  EXPECT_EQ(f.data[1], 0xFF);
  EXPECT_EQ(f.data[2], 0x34);
  EXPECT_EQ(f.data[3], 0x12);
  EXPECT_EQ(f.data[5], 0xFF);
  EXPECT_EQ(crc_in_frame(f), crc_by_document(f, kAddr));
  const TorqueData d = decode_torque(f);
  EXPECT_EQ(d.tau_s, -2);
  EXPECT_EQ(d.tau_m, 0x1234);
}

TEST(CanProtocol, SyncAndStopFrameLayout) {
  const CanFrame s = encode_sync(0xCAFEBABEu, kAddr);
  EXPECT_EQ(s.id, 0x080);
  EXPECT_EQ(s.data[0], 0xBE);
  EXPECT_EQ(s.data[3], 0xCA);
  EXPECT_EQ(s.data[4], 0);
  EXPECT_EQ(s.data[5], 0xBE);
  EXPECT_EQ(decode_sync(s), 0xCAFEBABEu);
  EXPECT_EQ(crc_in_frame(s), crc_by_document(s, kAddr));

  const CanFrame t = encode_stop(9, {kStopAsserted | kStopCollision, 4, 0xABCDEFu}, kAddr);
  EXPECT_EQ(t.id, 0x010);
  EXPECT_EQ(t.data[0], kStopAsserted | kStopCollision);
  EXPECT_EQ(t.data[1], 4);
  EXPECT_EQ(t.data[2], 0xEF);
  EXPECT_EQ(t.data[3], 0xCD);
  EXPECT_EQ(t.data[4], 0xAB);
  EXPECT_EQ(t.data[5], 9);
  const StopData d = decode_stop(t);
  EXPECT_EQ(d.link, 4);
  EXPECT_EQ(d.fault, 0xABCDEFu);
}

TEST(CanProtocol, CrcBindsIdentifierAddressAndEveryDataByte) {
  const CanFrame f = encode_position(1, 7, {123456, 0}, kAddr);
  EXPECT_TRUE(crc_matches(f, kAddr));
  EXPECT_FALSE(crc_matches(f, kAddr ^ 1));  // another sender (masquerade)
  CanFrame other_id = f;
  other_id.id = position_id(2);  // the same bytes under another identifier (addressing)
  EXPECT_FALSE(crc_matches(other_id, kAddr));
  for (int byte = 0; byte < 8; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      CanFrame g = f;
      g.data[byte] ^= static_cast<std::uint8_t>(1u << bit);
      EXPECT_FALSE(crc_matches(g, kAddr)) << "byte " << byte << " bit " << bit;
    }
  }
  CanFrame short_frame = f;
  short_frame.dlc = 7;
  EXPECT_FALSE(crc_matches(short_frame, kAddr));
}

TEST(CanProtocol, ClassifiesIdentifiers) {
  int j = 0;
  EXPECT_EQ(classify(0x010, j), FrameKind::kStop);
  EXPECT_EQ(classify(0x080, j), FrameKind::kSync);
  EXPECT_EQ(classify(0x10F, j), FrameKind::kPosition);
  EXPECT_EQ(j, 15);
  EXPECT_EQ(classify(0x180, j), FrameKind::kTorque);
  EXPECT_EQ(j, 0);
  EXPECT_EQ(classify(0x110, j), FrameKind::kUnknown);
  EXPECT_EQ(j, -1);
  EXPECT_EQ(classify(0x7FF, j), FrameKind::kUnknown);
}

}  // namespace
}  // namespace tauguard::hal::can
