#include "tauguard/hal/fri/command_codec.hpp"

#include <cmath>

#include "tauguard/hal/fri/little_endian.hpp"

namespace tauguard::fri {
namespace {

template <int N>
void store_array(std::uint8_t* d, std::size_t offset, const float (&v)[N]) {
  for (int i = 0; i < N; ++i) store_f32(d + offset + 4 * static_cast<std::size_t>(i), v[i]);
}
// Loads an array; returns the index of the first non-finite element, or -1.
template <int N>
int load_array(const std::uint8_t* d, std::size_t offset, float (&v)[N]) {
  int bad = -1;
  for (int i = 0; i < N; ++i) {
    v[i] = load_f32(d + offset + 4 * static_cast<std::size_t>(i));
    if (bad < 0 && !std::isfinite(v[i])) bad = i;
  }
  return bad;
}

}  // namespace

Command mirrored_reply(const Measurement& m, std::uint16_t own_send_seq) {
  Command c;
  c.head = {own_send_seq, m.head.send_seq, static_cast<std::uint16_t>(kCommandSize), kCommandId};
  c.cmd_flags = kCmdJntPos;
  for (int j = 0; j < kJoints; ++j) c.jnt_pos[j] = m.cmd_jnt_pos[j] + m.cmd_jnt_pos_fri_offset[j];
  // Not enabled by cmdFlags, but sent consistent: the KRC's own Cartesian command.
  for (int i = 0; i < 12; ++i) c.cart_pos[i] = m.cmd_cart_pos[i];
  return c;
}

void encode_command(const Command& c, std::uint8_t* d) {
  store_u16(d + off::kSendSeq, c.head.send_seq);
  store_u16(d + off::kReflSeq, c.head.refl_seq);
  store_u16(d + off::kPacketSize, c.head.packet_size);
  store_u16(d + off::kDatagramId, c.head.datagram_id);
  store_array(d, off::kKrlReal, c.krl.real_data);
  for (int i = 0; i < kKrlValues; ++i) store_i32(d + off::kKrlInt + 4 * static_cast<std::size_t>(i), c.krl.int_data[i]);
  store_u16(d + off::kKrlBool, c.krl.bool_data);
  store_u16(d + off::kKrlFill, c.krl.fill);
  store_u32(d + off::kCmdFlags, c.cmd_flags);
  store_array(d, off::kJntPos, c.jnt_pos);
  store_array(d, off::kCartPos, c.cart_pos);
  store_array(d, off::kAddJntTrq, c.add_jnt_trq);
  store_array(d, off::kAddTcpFT, c.add_tcp_ft);
  store_array(d, off::kJntStiffness, c.jnt_stiffness);
  store_array(d, off::kJntDamping, c.jnt_damping);
  store_array(d, off::kCartStiffness, c.cart_stiffness);
  store_array(d, off::kCartDamping, c.cart_damping);
}

ParseResult parse_command(const std::uint8_t* d, std::size_t size, Command& c) {
  if (d == nullptr || size < kCommandSize) return {Rejection::kTruncated, "datagram", -1};
  if (size > kCommandSize) return {Rejection::kOversized, "datagram", -1};
  if (load_u16(d + off::kDatagramId) != kCommandId) return {Rejection::kWrongDatagramId, "datagramId", -1};
  if (load_u16(d + off::kPacketSize) != kCommandSize) return {Rejection::kWrongPacketSize, "packetSize", -1};
  c.head = {load_u16(d + off::kSendSeq), load_u16(d + off::kReflSeq), load_u16(d + off::kPacketSize),
            load_u16(d + off::kDatagramId)};
  ParseResult r;
  const auto check = [&r](int bad, const char* name) {
    if (bad >= 0 && r.ok()) r = {Rejection::kNonFinite, name, bad};
  };
  check(load_array(d, off::kKrlReal, c.krl.real_data), "realData");
  for (int i = 0; i < kKrlValues; ++i) c.krl.int_data[i] = load_i32(d + off::kKrlInt + 4 * static_cast<std::size_t>(i));
  c.krl.bool_data = load_u16(d + off::kKrlBool);
  c.krl.fill = load_u16(d + off::kKrlFill);
  c.cmd_flags = load_u32(d + off::kCmdFlags);
  check(load_array(d, off::kJntPos, c.jnt_pos), "jntPos");
  check(load_array(d, off::kCartPos, c.cart_pos), "cartPos");
  check(load_array(d, off::kAddJntTrq, c.add_jnt_trq), "addJntTrq");
  check(load_array(d, off::kAddTcpFT, c.add_tcp_ft), "addTcpFT");
  check(load_array(d, off::kJntStiffness, c.jnt_stiffness), "jntStiffness");
  check(load_array(d, off::kJntDamping, c.jnt_damping), "jntDamping");
  check(load_array(d, off::kCartStiffness, c.cart_stiffness), "cartStiffness");
  check(load_array(d, off::kCartDamping, c.cart_damping), "cartDamping");
  return r;
}

}  // namespace tauguard::fri
