#include "tauguard/host_sim/fri_krc/lwr_datagram.hpp"

namespace tauguard::sim {

fri::Measurement lwr_measurement(const RigidBody& nominal, const LwrState& s, std::uint16_t seq, double t,
                                 double period_s) {
  using namespace fri;
  Measurement m;
  m.head = {seq, 0, static_cast<std::uint16_t>(kMeasurementSize), kMeasurementId};
  m.timestamp = static_cast<float>(t);
  m.state = static_cast<std::uint16_t>(FriState::kMonitor);
  m.quality = static_cast<std::uint16_t>(FriQuality::kPerfect);
  m.desired_msr_sample_time = m.desired_cmd_sample_time = static_cast<float>(period_s);
  m.answer_rate = 1.0f;
  m.power = kAllDrivesPowered;
  m.control = static_cast<std::uint16_t>(FriControl::kPosition);
  const Vec g = nominal.gravity(s.q_measured);
  const Mat M = nominal.mass_matrix(s.q_measured);
  const int flange = nominal.dof() - 1;
  const Eigen::Isometry3d pose = nominal.link_pose(s.q_measured, flange);
  const auto J = nominal.point_jacobian(s.q_measured, flange, Eigen::Vector3d::Zero());
  for (int j = 0; j < kJoints; ++j) {
    m.temperature[j] = 30.0f;
    m.msr_jnt_pos[j] = static_cast<float>(s.q_measured[j]);
    m.cmd_jnt_pos[j] = static_cast<float>(s.q_commanded[j]);
    m.msr_jnt_trq[j] = static_cast<float>(s.tau_sensor[j]);
    m.gravity[j] = static_cast<float>(g[j]);
    m.est_ext_jnt_trq[j] = static_cast<float>(s.tau_sensor[j] - g[j]);
    for (int k = 0; k < kJoints; ++k) m.mass_matrix[j * kJoints + k] = static_cast<float>(M(j, k));
    for (int r = 0; r < 3; ++r) m.jacobian[r * kJoints + j] = static_cast<float>(J(r, j));
  }
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m.msr_cart_pos[r * 4 + c] = static_cast<float>(pose.linear()(r, c));
    m.msr_cart_pos[r * 4 + 3] = static_cast<float>(pose.translation()[r]);
  }
  for (int i = 0; i < 12; ++i) m.cmd_cart_pos[i] = m.msr_cart_pos[i];
  return m;
}

}  // namespace tauguard::sim
