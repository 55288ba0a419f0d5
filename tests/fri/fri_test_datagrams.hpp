// A plausible LWR measurement datagram for the FRI tests: the arm at a bent pose at rest,
// in monitor mode, with every field inside the plausible ranges.
#pragma once

#include <array>
#include <cstdint>

#include "tauguard/hal/fri/measurement_codec.hpp"

namespace tauguard::fri::test {

inline Measurement plausible_measurement(std::uint16_t seq) {
  Measurement m;
  m.head = {seq, 0, static_cast<std::uint16_t>(kMeasurementSize), kMeasurementId};
  m.timestamp = 0.001f * seq;
  m.state = static_cast<std::uint16_t>(FriState::kMonitor);
  m.quality = static_cast<std::uint16_t>(FriQuality::kPerfect);
  m.desired_msr_sample_time = m.desired_cmd_sample_time = 0.001f;
  m.power = kAllDrivesPowered;
  m.control = static_cast<std::uint16_t>(FriControl::kJointImpedance);
  const float q[kJoints] = {0.1f, 0.5f, -0.2f, -1.2f, 0.3f, 0.4f, 0.0f};
  for (int j = 0; j < kJoints; ++j) {
    m.temperature[j] = 35.0f;
    m.msr_jnt_pos[j] = q[j];
    m.cmd_jnt_pos[j] = q[j] - 0.01f;
    m.cmd_jnt_pos_fri_offset[j] = 0.01f * static_cast<float>(j);
    m.msr_jnt_trq[j] = 2.0f * static_cast<float>(j) - 5.0f;
    m.gravity[j] = m.msr_jnt_trq[j];
    m.mass_matrix[j * kJoints + j] = 0.5f;
  }
  for (int i = 0; i < 12; i += 5) m.msr_cart_pos[i] = m.cmd_cart_pos[i] = 1.0f;  // identity rotation
  m.msr_cart_pos[3] = m.cmd_cart_pos[3] = 0.4f;
  m.msr_cart_pos[11] = m.cmd_cart_pos[11] = 0.9f;
  return m;
}

inline std::array<std::uint8_t, kMeasurementSize> encoded(const Measurement& m) {
  std::array<std::uint8_t, kMeasurementSize> b{};
  encode_measurement(m, b.data());
  return b;
}

}  // namespace tauguard::fri::test
