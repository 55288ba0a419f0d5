// The FRI datagram codec: byte layout, round trips, and every rejection reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "tauguard/hal/fri/command_codec.hpp"
#include "tauguard/hal/fri/little_endian.hpp"
#include "fri_test_datagrams.hpp"

namespace tauguard::fri {
namespace {

using test::encoded;
using test::plausible_measurement;

const PlausibleRanges kRanges = lwr4_plausible_ranges();

ParseResult parse(const std::uint8_t* d, std::size_t n) {
  Measurement m;
  return parse_measurement(d, n, kRanges, m);
}

TEST(FriCodec, LittleEndianPiPattern) {
  // The vendor's byte-order self-test: DB 0F 49 40 reads as pi.
  const std::uint8_t b[4] = {0xDB, 0x0F, 0x49, 0x40};
  EXPECT_FLOAT_EQ(load_f32(b), 3.14159265f);
  std::uint8_t out[4];
  store_f32(out, load_f32(b));
  EXPECT_EQ(0, std::memcmp(b, out, 4));
  store_u16(out, 0x2006);
  EXPECT_EQ(out[0], 0x06);
  EXPECT_EQ(out[1], 0x20);
}

TEST(FriCodec, MeasurementFieldsAtTheirOffsets) {
  Measurement m = plausible_measurement(513);
  m.msr_jnt_trq[6] = -7.25f;
  m.gravity[6] = 1.5f;
  m.krl.bool_data = 0x8001;
  m.krl.int_data[15] = -42;
  const auto b = encoded(m);
  EXPECT_EQ(load_u16(b.data() + 0), 513);
  EXPECT_EQ(load_u16(b.data() + 4), 916);
  EXPECT_EQ(load_u16(b.data() + 6), 0x2006);
  EXPECT_EQ(load_i32(b.data() + 72 + 60), -42);
  EXPECT_EQ(load_u16(b.data() + 136), 0x8001);
  EXPECT_FLOAT_EQ(load_f32(b.data() + 216), 0.1f);          // msrJntPos[0]
  EXPECT_FLOAT_EQ(load_f32(b.data() + 444 + 24), -7.25f);   // msrJntTrq[6]
  EXPECT_FLOAT_EQ(load_f32(b.data() + 912), 1.5f);          // gravity[6], the last field
  EXPECT_EQ(load_u16(b.data() + 180), 0x7F);                // power
}

TEST(FriCodec, MeasurementRoundTrip) {
  Measurement m = plausible_measurement(65535);
  m.jacobian[41] = 0.75f;
  m.est_ext_tcp_ft[5] = -3.0f;
  m.miss_counter = 123456;
  const auto b = encoded(m);
  Measurement back;
  const ParseResult r = parse_measurement(b.data(), b.size(), kRanges, back);
  ASSERT_TRUE(r.ok()) << rejection_name(r.reason) << " " << r.field;
  EXPECT_EQ(back.head.send_seq, 65535);
  EXPECT_EQ(back.miss_counter, 123456u);
  EXPECT_FLOAT_EQ(back.jacobian[41], 0.75f);
  EXPECT_FLOAT_EQ(back.est_ext_tcp_ft[5], -3.0f);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(back.msr_jnt_pos[j], m.msr_jnt_pos[j]);
    EXPECT_EQ(back.msr_jnt_trq[j], m.msr_jnt_trq[j]);
  }
  EXPECT_EQ(0, std::memcmp(encoded(back).data(), b.data(), b.size()));
}

TEST(FriCodec, FramingRejections) {
  auto b = encoded(plausible_measurement(1));
  EXPECT_EQ(parse(b.data(), 915).reason, Rejection::kTruncated);
  EXPECT_EQ(parse(b.data(), 0).reason, Rejection::kTruncated);
  EXPECT_EQ(parse(nullptr, 916).reason, Rejection::kTruncated);
  std::vector<std::uint8_t> longer(b.begin(), b.end());
  longer.push_back(0);
  EXPECT_EQ(parse(longer.data(), longer.size()).reason, Rejection::kOversized);
  store_u16(b.data() + 6, kCommandId);
  EXPECT_EQ(parse(b.data(), b.size()).reason, Rejection::kWrongDatagramId);
  store_u16(b.data() + 6, kMeasurementId);
  store_u16(b.data() + 4, 376);
  EXPECT_EQ(parse(b.data(), b.size()).reason, Rejection::kWrongPacketSize);
  store_u16(b.data() + 4, 916);
  EXPECT_TRUE(parse(b.data(), b.size()).ok());
}

TEST(FriCodec, NonFiniteFloatsNameTheField) {
  const auto good = encoded(plausible_measurement(7));
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::signaling_NaN()};
  // Every float offset of the layout, one at a time.
  int checked = 0;
  for (std::size_t offset = 8; offset + 4 <= kMeasurementSize; offset += 4) {
    const bool integer = (offset >= 72 && offset < 140) || (offset >= 144 && offset < 148) ||
                         (offset >= 176 && offset < 188);
    if (integer) continue;
    for (float v : bad) {
      auto b = good;
      store_f32(b.data() + offset, v);
      const ParseResult r = parse(b.data(), b.size());
      ASSERT_EQ(r.reason, Rejection::kNonFinite) << "offset " << offset;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4 * ((916 - 8) / 4 - 16 - 1 - 1 - 3));
  auto b = good;
  store_f32(b.data() + off::kMsrJntTrq + 8, std::nanf(""));
  const ParseResult r = parse(b.data(), b.size());
  EXPECT_STREQ(r.field, "msrJntTrq");
  EXPECT_EQ(r.index, 2);
}

TEST(FriCodec, RangeRejections) {
  const auto expect = [](Measurement m, Rejection want, const char* field) {
    const auto b = encoded(m);
    const ParseResult r = parse(b.data(), b.size());
    EXPECT_EQ(r.reason, want) << rejection_name(r.reason) << " " << r.field;
    EXPECT_STREQ(r.field, field);
  };
  Measurement m = plausible_measurement(3);
  m.state = 3;
  expect(m, Rejection::kBadState, "state");
  m = plausible_measurement(3);
  m.quality = 4;
  expect(m, Rejection::kBadQuality, "quality");
  m = plausible_measurement(3);
  m.control = 9;
  expect(m, Rejection::kBadControlMode, "control");
  m = plausible_measurement(3);
  m.desired_msr_sample_time = 0.0005f;
  expect(m, Rejection::kBadSampleTime, "desiredMsrSampleTime");
  m = plausible_measurement(3);
  m.desired_cmd_sample_time = 0.2f;
  expect(m, Rejection::kBadSampleTime, "desiredCmdSampleTime");
  // Joint 2's limit is 120 degrees (2.0944 rad), plus the 2 degree margin.
  m = plausible_measurement(3);
  m.msr_jnt_pos[1] = 2.12f;
  expect(m, Rejection::kNone, "");
  m.msr_jnt_pos[1] = 2.14f;
  expect(m, Rejection::kJointPositionOutOfRange, "msrJntPos");
  m = plausible_measurement(3);
  m.cmd_jnt_pos[0] = 3.1f;  // + offset 0: beyond 170 + 2 degrees
  expect(m, Rejection::kCommandedPositionOutOfRange, "cmdJntPos+cmdJntPosFriOffset");
  // Joint 6's torque limit is 38 N m: 1.5 times is the bound.
  m = plausible_measurement(3);
  m.msr_jnt_trq[5] = -56.0f;
  expect(m, Rejection::kNone, "");
  m.msr_jnt_trq[5] = -58.0f;
  expect(m, Rejection::kJointTorqueOutOfRange, "msrJntTrq");
  m = plausible_measurement(3);
  m.est_ext_jnt_trq[0] = 400.0f;
  expect(m, Rejection::kExternalTorqueOutOfRange, "estExtJntTrq");
  m = plausible_measurement(3);
  m.gravity[3] = 200.0f;
  expect(m, Rejection::kGravityOutOfRange, "gravity");
  m = plausible_measurement(3);
  m.mass_matrix[2 * kJoints + 2] = 0.0f;
  expect(m, Rejection::kMassMatrixImplausible, "massMatrix");
  m = plausible_measurement(3);
  m.mass_matrix[1] = 60.0f;
  expect(m, Rejection::kMassMatrixImplausible, "massMatrix");
  m = plausible_measurement(3);
  m.msr_cart_pos[7] = 2.0f;  // py beyond reach
  expect(m, Rejection::kCartesianOutOfRange, "msrCartPos");
  m = plausible_measurement(3);
  m.cmd_cart_pos[1] = 1.2f;  // a rotation element above 1
  expect(m, Rejection::kCartesianOutOfRange, "cmdCartPos");
}

TEST(FriCodec, MirroredReplyAndCommandRoundTrip) {
  const Measurement m = plausible_measurement(40000);
  Command c = mirrored_reply(m, 17);
  EXPECT_EQ(c.head.refl_seq, 40000);
  EXPECT_EQ(c.head.send_seq, 17);
  EXPECT_EQ(c.cmd_flags, kCmdJntPos);
  for (int j = 0; j < kJoints; ++j) EXPECT_FLOAT_EQ(c.jnt_pos[j], m.cmd_jnt_pos[j] + m.cmd_jnt_pos_fri_offset[j]);
  set_krl_bool(c.krl, 1, true);
  set_krl_bool(c.krl, 16, true);
  set_krl_int(c.krl, 2, 5);
  set_krl_int(c.krl, 16, -1);
  std::uint8_t b[kCommandSize];
  encode_command(c, b);
  EXPECT_EQ(load_u16(b + 2), 40000);
  EXPECT_EQ(load_u16(b + 4), 376);
  EXPECT_EQ(load_u16(b + 6), 0x1005);
  EXPECT_EQ(load_u16(b + 136), 0x8001);
  EXPECT_EQ(load_i32(b + 76), 5);
  EXPECT_EQ(load_u32(b + 140), 1u);
  EXPECT_FLOAT_EQ(load_f32(b + 144 + 4), m.cmd_jnt_pos[1] + m.cmd_jnt_pos_fri_offset[1]);
  Command back;
  ASSERT_TRUE(parse_command(b, sizeof b, back).ok());
  EXPECT_TRUE(krl_bool(back.krl, 1));
  EXPECT_FALSE(krl_bool(back.krl, 2));
  EXPECT_TRUE(krl_bool(back.krl, 16));
  EXPECT_EQ(krl_int(back.krl, 2), 5);
  EXPECT_EQ(krl_int(back.krl, 16), -1);
  EXPECT_EQ(parse_command(b, 375, back).reason, Rejection::kTruncated);
  store_f32(b + off::kAddJntTrq, std::numeric_limits<float>::infinity());
  EXPECT_EQ(parse_command(b, sizeof b, back).reason, Rejection::kNonFinite);
  EXPECT_STREQ(parse_command(b, sizeof b, back).field, "addJntTrq");
}

TEST(FriCodec, RejectionNamesAreDistinct) {
  for (int i = 0; i < kNumRejections; ++i) {
    for (int k = i + 1; k < kNumRejections; ++k) {
      EXPECT_STRNE(rejection_name(static_cast<Rejection>(i)), rejection_name(static_cast<Rejection>(k)));
    }
    EXPECT_STRNE(rejection_name(static_cast<Rejection>(i)), "unknown");
  }
}

}  // namespace
}  // namespace tauguard::fri
