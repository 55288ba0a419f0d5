// Datagrams of an LWR at rest whose torque sensors read exactly the model's gravity torque
// (so the detector sees no external torque), with an optional extra torque on one joint
// from a given datagram on: the simplest collision the shim must flag.
#pragma once

#include <cstdint>
#include <vector>

#include "fri_test_datagrams.hpp"
#include "lwr4/lwr4_model.hpp"

namespace tauguard::fri::test {

struct RestingArm {
  double q[kJoints] = {0.1, 0.5, -0.2, -1.2, 0.3, 0.4, 0.0};
  int push_joint = -1;           // 0-based; -1: no push
  std::uint16_t push_from = 0;   // first datagram (sendSeqCount) with the push
  float push_Nm = 0;

  Measurement at(std::uint16_t seq) const {
    Measurement m = plausible_measurement(seq);
    double g[kJoints];
    ::tauguard::generated::lwr4::gravity(q, g);
    for (int j = 0; j < kJoints; ++j) {
      m.msr_jnt_pos[j] = static_cast<float>(q[j]);
      m.cmd_jnt_pos[j] = static_cast<float>(q[j]);
      m.cmd_jnt_pos_fri_offset[j] = 0.0f;
      m.gravity[j] = static_cast<float>(g[j]);
      m.msr_jnt_trq[j] = static_cast<float>(g[j]);
    }
    // A push by the environment changes what the sensor reads (sign: either will do).
    if (push_joint >= 0 && static_cast<std::uint16_t>(seq - push_from) < 0x8000u) m.msr_jnt_trq[push_joint] += push_Nm;
    return m;
  }
  std::array<std::uint8_t, kMeasurementSize> bytes(std::uint16_t seq) const { return encoded(at(seq)); }
};

}  // namespace tauguard::fri::test
