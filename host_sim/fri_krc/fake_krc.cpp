#include "tauguard/host_sim/fri_krc/fake_krc.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "tauguard/host_sim/contact/force_profile.hpp"
#include "tauguard/hal/fri/command_codec.hpp"
#include "tauguard/hal/fri/measurement_codec.hpp"
#include "tauguard/host_sim/fri_krc/krc_socket.hpp"
#include "tauguard/host_sim/fri_krc/lwr_datagram.hpp"
#include "tauguard/host_sim/motion/controller.hpp"
#include "tauguard/host_sim/motion/gains.hpp"
#include "tauguard/formats/trajectory/via_points.hpp"
#include "tauguard/host_sim/plant/plant.hpp"
#include "tauguard/formats/robot/load.hpp"

namespace tauguard::sim {
namespace {

// The push as joint torques, J^T F at the contact point (the force's direction is fixed in
// the base frame).
class Push final : public ExternalTorque {
 public:
  Push(const RigidBody& body, const ForceProfile& f) : body_(body), f_(f) {}
  Vec joint_torque(double t, const Vec& q, const Vec&) override {
    const double mag = f_.magnitude(t);
    if (mag <= 0) return Vec::Zero(q.size());
    const ContactSite& s = f_.site();
    return body_.point_jacobian(q, s.link, s.point).transpose() * (mag * f_.direction());
  }

 private:
  const RigidBody& body_;
  const ForceProfile& f_;
};

// A slow motion of the first four joints out and back from a bent pose (away from the
// joint limits and the stretched singularity), at rest at its ends.
ViaPointTrajectory krc_motion(double duration) {
  Vec a(7), b(7);
  a << 0.0, 0.6, 0.0, -1.2, 0.0, 0.5, 0.0;
  b << 0.1, 0.65, -0.08, -1.15, 0.0, 0.5, 0.0;
  const double T = std::max(duration, 1.0);
  return ViaPointTrajectory({0.0, 0.5 * T, T}, {a, b, a});
}

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size() - 1), std::floor(p * static_cast<double>(v.size()))));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

FakeKrcResult run_fake_krc(const FakeKrcOptions& o) {
  const robot::RobotDescription nominal = robot::load(o.robot_file);
  if (nominal.dof() != fri::kJoints) {
    throw std::runtime_error(o.robot_file + ": " + std::to_string(nominal.dof()) + " joints; the FRI carries 7 (an LWR)");
  }
  if (o.link < 1 || o.link > fri::kJoints) throw std::runtime_error("collision link " + std::to_string(o.link) + " outside 1..7");
  // The LWR's reflected motor inertias (gear ratio 160), on the motor side of the torque
  // sensors, as the shipped LWR scenes add them (host_sim/scenes/ci-short-lwr.yaml): the
  // robot file's links carry none, and without them the PD on the light wrist joints is
  // unstable at 1 kHz.
  robot::RobotDescription truth = nominal;
  const double rotor[7] = {1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1};
  for (int j = 0; j < 7; ++j) truth.links[static_cast<std::size_t>(j)].rotor_inertia += rotor[j];
  PlantOptions po;
  po.control_period_s = o.period_s;
  Plant plant(truth, po);
  const RigidBody nominal_body(nominal);
  const ViaPointTrajectory traj = krc_motion(o.duration_s);

  ControllerConfig cc;
  cc.gains = lwr4_table5_6();
  cc.period = o.period_s;
  cc.torque_limit = Vec(7);
  for (int j = 0; j < 7; ++j) cc.torque_limit[j] = nominal.joints[static_cast<std::size_t>(j)].limits.torque;
  cc.gravity = [&nominal_body](const Vec& q) { return nominal_body.gravity(q); };
  PidController controller(cc);

  const ForceProfile push = ForceProfile::ramp("fake KRC push", ContactSite{o.link - 1, o.point}, o.direction, o.peak_N,
                                               o.rise_s, o.hold_s, o.fall_s, o.collision ? o.start_s : 1e9);
  Push push_torque(plant.model(), push);

  KrcSocket socket(o.address, o.port);
  FakeKrcResult res;
  const auto cycles = static_cast<std::uint64_t>(std::llround(o.duration_s / o.period_s));
  std::vector<double> latencies;
  latencies.reserve(cycles);
  std::uint8_t out[fri::kMeasurementSize];
  std::uint8_t in[fri::kCommandSize + 1];
  const Reference r0 = traj.at(0.0);
  plant.reset(r0.q, r0.qd);
  Vec q_previous = plant.measure().q_encoder, hold;
  bool holding = false;
  // follow_remote: the remote's joint command, first the start position (as the datagram's
  // floats carry it, so that a mirrored reply does not count as a move).
  Vec remote = r0.q.cast<float>().cast<double>();
  Vec remote_previous = remote;
  std::uint16_t seq = o.first_seq;
  const auto wall0 = std::chrono::steady_clock::now();
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);

  for (std::uint64_t k = 0; k < cycles; ++k, ++seq) {
    const double t = static_cast<double>(k) * o.period_s;
    const Measurement& meas = plant.measure();
    Reference ref = holding ? Reference{hold, Vec::Zero(7), Vec::Zero(7)} : traj.at(t);
    if (o.follow_remote && !holding) {
      // The remote's command is the next cycle's reference; its rate is the difference.
      ref = Reference{remote, (remote - remote_previous) / o.period_s, Vec::Zero(7)};
      res.max_tracking_error_rad = std::max(res.max_tracking_error_rad, (meas.q_encoder - remote).cwiseAbs().maxCoeff());
    }
    fri::Measurement m = lwr_measurement(nominal_body, LwrState{meas.q_encoder, *meas.tau_s, ref.q}, seq, t, o.period_s);
    if (o.follow_remote) m.state = static_cast<std::uint16_t>(fri::FriState::kCommand);
    if (res.contact_cycle < 0 && push.magnitude(t) > kContactThresholdN) res.contact_cycle = static_cast<std::int64_t>(k);
    if (o.keep_datagrams) res.sent.push_back(m);
    fri::encode_measurement(m, out);

    if (o.real_time) {  // 1 kHz at the wall clock: sleep to the cycle's start
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
      next.tv_nsec += static_cast<long>(o.period_s * 1e9);
      while (next.tv_nsec >= 1000000000L) {
        next.tv_nsec -= 1000000000L;
        ++next.tv_sec;
      }
    }
    const auto sent_at = std::chrono::steady_clock::now();
    socket.send(out, sizeof out);
    ++res.cycles;
    // Wait for the reply to this datagram; replies to earlier ones are stale.
    bool answered = false;
    for (;;) {
      const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent_at).count();
      if (waited >= o.reply_timeout_s) break;
      const long n = socket.receive(in, sizeof in, o.reply_timeout_s - waited);
      if (n < 0) break;
      const double latency = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent_at).count();
      fri::Command c;
      if (!fri::parse_command(in, static_cast<std::size_t>(n), c).ok()) {
        ++res.malformed;
        continue;
      }
      if (c.head.refl_seq != seq) {
        ++res.stale;
        continue;
      }
      answered = true;
      ++res.replies;
      latencies.push_back(latency);
      if (latency > o.late_s) ++res.late;
      if (o.follow_remote) {
        Vec next(7);
        for (int j = 0; j < 7; ++j) next[j] = c.jnt_pos[j];
        if (next != remote) ++res.commands_moved;
        remote_previous = remote;
        remote = next;
      } else {
        for (int j = 0; j < 7; ++j) {
          if (c.jnt_pos[j] != m.cmd_jnt_pos[j] + m.cmd_jnt_pos_fri_offset[j]) {
            ++res.mirror_errors;
            break;
          }
        }
      }
      const auto fault = static_cast<std::uint32_t>(fri::krl_int(c.krl, o.fault_int));
      res.max_fault_code |= fault;
      if (res.flag_cycle < 0 && fri::krl_bool(c.krl, o.collision_bool)) {
        res.flag_cycle = static_cast<std::int64_t>(k);
        res.flag_joint = fri::krl_int(c.krl, o.joint_int);
        res.flag_fault_code = fault;
        if (o.stop_on_flag) {  // the KRL program's BRAKE: hold the measured position
          holding = true;
          hold = meas.q_encoder;
        }
      }
      break;
    }
    if (!answered) ++res.missed;

    const Vec qd_est = k == 0 ? Vec(Vec::Zero(7)) : Vec((meas.q_encoder - q_previous) / o.period_s);
    q_previous = meas.q_encoder;
    plant.step(controller.update(ref, meas.q_encoder, qd_est), &push_torque);
  }
  res.q_end = plant.measure().q_encoder;
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  res.latency_median_s = quantile(latencies, 0.5);
  res.latency_p99_s = quantile(latencies, 0.99);
  res.latency_max_s = latencies.empty() ? 0 : *std::max_element(latencies.begin(), latencies.end());
  return res;
}

}  // namespace tauguard::sim
