// The FRI datagrams as plain C++ values, one member per wire field (fri_layout.hpp gives
// the offsets). The codec (measurement_codec.hpp, command_codec.hpp) converts between these
// and the wire bytes field by field.
#pragma once

#include <cstdint>

#include "tauguard/hal/fri/fri_layout.hpp"

namespace tauguard::fri {

struct Header {
  std::uint16_t send_seq = 0;     // sender's counter, wraps 65535 -> 0
  std::uint16_t refl_seq = 0;     // the remote's echo of the last measurement's send_seq
  std::uint16_t packet_size = 0;  // 916 or 376
  std::uint16_t datagram_id = 0;  // 0x2006 or 0x1005
};

// KRL's $FRI_TO_* (measurement) or $FRI_FRM_* (command) variables; C index i is KRL i+1.
struct KrlBlock {
  float real_data[kKrlValues] = {};
  std::int32_t int_data[kKrlValues] = {};
  std::uint16_t bool_data = 0;  // bit i = KRL bool i+1
  std::uint16_t fill = 0;
};

struct Measurement {
  Header head;
  KrlBlock krl;
  // Interface state.
  float timestamp = 0;
  std::uint16_t state = 0;    // FriState
  std::uint16_t quality = 0;  // FriQuality
  float desired_msr_sample_time = 0, desired_cmd_sample_time = 0, safety_limits = 0;
  float answer_rate = 0, latency = 0, jitter = 0, miss_rate = 0;
  std::uint32_t miss_counter = 0;
  // Robot state.
  std::uint16_t power = 0, control = 0, error = 0, warning = 0;
  float temperature[kJoints] = {};
  // Measured data.
  float msr_jnt_pos[kJoints] = {};
  float msr_cart_pos[12] = {};
  float cmd_jnt_pos[kJoints] = {};
  float cmd_jnt_pos_fri_offset[kJoints] = {};
  float cmd_cart_pos[12] = {};
  float cmd_cart_pos_fri_offset[12] = {};
  float msr_jnt_trq[kJoints] = {};
  float est_ext_jnt_trq[kJoints] = {};
  float est_ext_tcp_ft[6] = {};
  float jacobian[6 * kJoints] = {};
  float mass_matrix[kJoints * kJoints] = {};
  float gravity[kJoints] = {};
};

struct Command {
  Header head;
  KrlBlock krl;
  std::uint32_t cmd_flags = 0;
  float jnt_pos[kJoints] = {};
  float cart_pos[12] = {};
  float add_jnt_trq[kJoints] = {};
  float add_tcp_ft[6] = {};
  float jnt_stiffness[kJoints] = {};
  float jnt_damping[kJoints] = {};
  float cart_stiffness[6] = {};
  float cart_damping[6] = {};
};

}  // namespace tauguard::fri
