// Command datagrams (remote -> KRC, 376 bytes): the shim's reply to a measurement, its
// encoding, and parsing (for the fake KRC in host_sim, which checks every reply).
#pragma once

#include <cstddef>
#include <cstdint>

#include "tauguard/hal/fri/datagrams.hpp"
#include "tauguard/hal/fri/measurement_codec.hpp"

namespace tauguard::fri {

// The reply to measurement m that commands nothing new: header (own send_seq, refl_seq =
// m's sendSeqCount, 376, 0x1005), and jntPos = cmdJntPos + cmdJntPosFriOffset with
// cmdFlags = JNTPOS. That is the protocol's mirroring rule while FRI is not in command mode
// or the drives are off; the shim never moves the robot, so it mirrors in command mode too
// (the KRC's own command goes on unchanged). The KRL block is left zero for the caller.
Command mirrored_reply(const Measurement& m, std::uint16_t own_send_seq);

// Writes exactly kCommandSize bytes.
void encode_command(const Command& c, std::uint8_t* out);

// Length 376, datagramId 0x1005, packetSize 376, every float finite.
ParseResult parse_command(const std::uint8_t* data, std::size_t size, Command& out);

// KRL flag helpers; krl_index is KRL's 1-based index (1..16).
inline void set_krl_bool(KrlBlock& k, int krl_index, bool on) {
  const auto bit = static_cast<std::uint16_t>(1u << (krl_index - 1));
  k.bool_data = static_cast<std::uint16_t>(on ? (k.bool_data | bit) : (k.bool_data & ~bit));
}
inline bool krl_bool(const KrlBlock& k, int krl_index) { return (k.bool_data >> (krl_index - 1)) & 1u; }
inline void set_krl_int(KrlBlock& k, int krl_index, std::int32_t v) { k.int_data[krl_index - 1] = v; }
inline std::int32_t krl_int(const KrlBlock& k, int krl_index) { return k.int_data[krl_index - 1]; }

}  // namespace tauguard::fri
