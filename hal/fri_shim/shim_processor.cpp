#include "tauguard/hal/fri_shim/shim_processor.hpp"

#include <cmath>
#include <stdexcept>

#include "lwr4/lwr4_detector.hpp"
#include "tauguard/formats/calibration/calibration.hpp"
#include "tauguard/formats/calibration/calibration_apply.hpp"
#include "tauguard/formats/log/log_writer.hpp"

namespace tauguard::fri {

const char* commanded_torque_name(CommandedTorque c) { return c == CommandedTorque::kGravity ? "gravity" : "sensor"; }

detector::Parameters<kJoints> shim_parameters(CommandedTorque source, const std::string& calibration_file) {
  detector::Parameters<kJoints> p = detector::robots::lwr4::kDefaults;
  if (!calibration_file.empty()) {
    try {
      const calibration::Calibration c = calibration::load_calibration(calibration_file);
      calibration::check_calibration_matches(c, p);
      calibration::apply_calibration(c, "lwr4", p);
    } catch (const std::exception& e) {
      throw std::runtime_error(calibration_file + ": " + e.what());
    }
  }
  if (source == CommandedTorque::kSensor) {
    // The sensor measures the torque after the motor-side friction (plant eq.: tau_J =
    // tau_m - Ia qdd - tau_fr): what is left between it and the link is the link-side friction.
    for (int j = 0; j < kJoints; ++j) p.motor_friction[j] = p.link_friction[j];
  }
  return p;
}

ShimProcessor::ShimProcessor(const ShimConfig& config)
    : config_(config),
      det_config_(std::make_unique<detector::Config<Arith, kJoints>>(detector::quantize<Arith>(config_.parameters))),
      detector_(std::make_unique<Det>(*det_config_)) {}

ShimProcessor::~ShimProcessor() = default;

void ShimProcessor::close_log() {
  if (log_) log_->close();
}

ProcessOutcome ShimProcessor::process(const std::uint8_t* data, std::size_t size, std::uint8_t* reply) {
  ProcessOutcome o;
  Measurement& m = scratch_;
  o.parse = parse_measurement(data, size, config_.ranges, m);
  if (is_framing_rejection(o.parse.reason)) {
    counters_.add(o.parse.reason);
    return o;
  }
  // A datagram with bad content is stepped over if it is the next one: it then costs only
  // itself (the one after it continues the sequence), and the detector still sees the gap
  // in its own sequence input and raises kFaultSequenceJump.
  if (o.parse.ok()) {
    const Rejection seq = sequence_.observe(m.head.send_seq);
    if (seq != Rejection::kNone) o.parse = {seq, "sendSeqCount", -1};
  } else {
    sequence_.step_over(m.head.send_seq);
  }
  counters_.add(o.parse.reason);
  if (config_.reset_bool > 0 && krl_bool(m.krl, config_.reset_bool) && o.parse.ok()) shim_faults_ = 0;
  if (o.parse.ok()) {
    step_detector(m);
    o.stepped = true;
    if (log_ || !config_.log_file.empty()) log_row(m);
  } else if (o.parse.reason == Rejection::kSequenceRepeat || o.parse.reason == Rejection::kSequenceBackward ||
             o.parse.reason == Rejection::kSequenceJump) {
    shim_faults_ |= kShimFaultSequence;
  } else {
    shim_faults_ |= kShimFaultContent;
  }
  // A rejected datagram's command fields may be garbage (a NaN would go back to the KRC):
  // its reply mirrors the last accepted datagram's command, and echoes its own counter.
  if (o.parse.ok()) {
    last_good_ = m;
    has_good_ = true;
  } else if (!has_good_) {
    return o;  // nothing trustworthy to mirror yet: no reply (the KRC has not started FRI)
  }
  Command c = mirrored_reply(last_good_, ++send_seq_);
  c.head.refl_seq = m.head.send_seq;
  fill_flags(c, o);
  if (config_.play) play(o.parse.ok() ? m : last_good_, o.parse.ok(), c, o);
  encode_command(c, reply);
  o.reply = true;
  ++replies_;
  return o;
}

void ShimProcessor::play(const Measurement& m, bool accepted, Command& c, ProcessOutcome& o) {
  const PlayTable& t = *config_.play;
  const bool command_mode = m.state == static_cast<std::uint16_t>(FriState::kCommand) && m.power == kAllDrivesPowered;
  if (play_state_ == PlayState::kWaiting) {
    bool at_start = accepted && command_mode && !t.q.empty() && !o.stop &&
                    std::fabs(m.desired_cmd_sample_time - static_cast<float>(t.period_s)) <= 1e-6f;
    for (int j = 0; j < kJoints && at_start; ++j) {
      at_start = std::fabs(m.msr_jnt_pos[j] - t.q[0][static_cast<std::size_t>(j)]) <= t.start_tolerance_rad;
    }
    if (!at_start) return;  // keep mirroring
    play_state_ = PlayState::kPlaying;
  }
  if (play_state_ == PlayState::kPlaying) {
    if (!accepted || o.stop || !command_mode) {
      play_state_ = PlayState::kStopped;  // hold where the robot was last sent
    } else {
      play_hold_ = t.q[play_index_];
      if (++play_index_ == t.q.size()) play_state_ = PlayState::kDone;
    }
  }
  if (!command_mode) return;  // the KRC ignores the command outside command mode: mirror
  for (int j = 0; j < kJoints; ++j) c.jnt_pos[j] = play_hold_[static_cast<std::size_t>(j)];
  o.commanded = true;
}

const char* play_state_name(PlayState s) {
  switch (s) {
    case PlayState::kWaiting:
      return "waiting";
    case PlayState::kPlaying:
      return "playing";
    case PlayState::kStopped:
      return "stopped";
    case PlayState::kDone:
      return "done";
  }
  return "?";
}

void ShimProcessor::step_detector(const Measurement& m) {
  Det::InputT in;
  in.sequence = sequence_.extended();
  for (int j = 0; j < kJoints; ++j) {
    in.q[j] = Arith::angle(m.msr_jnt_pos[j]);
    in.tau_s[j] = Arith::signal(m.msr_jnt_trq[j]);
    in.tau_m[j] = Arith::signal(config_.commanded_torque == CommandedTorque::kSensor ? m.msr_jnt_trq[j] : m.gravity[j]);
  }
  in.reset = config_.reset_bool > 0 && krl_bool(m.krl, config_.reset_bool);
  const auto& out = detector_->step(in);
  if (out.collision && !was_collision_) joint_at_detection_ = out.candidate_joint + 1;
  if (!out.collision) joint_at_detection_ = 0;
  was_collision_ = out.collision;
}

void ShimProcessor::fill_flags(Command& c, ProcessOutcome& o) const {
  const auto& out = detector_->output();
  o.collision = out.collision;
  o.fault_code = out.latched_faults | shim_faults_;
  o.stop = out.safe_output || shim_faults_ != 0;
  o.joint = joint_at_detection_;
  if (config_.monitor_only) return;
  if (config_.collision_bool > 0) set_krl_bool(c.krl, config_.collision_bool, o.collision);
  if (config_.stop_bool > 0) set_krl_bool(c.krl, config_.stop_bool, o.stop);
  if (config_.joint_int > 0) set_krl_int(c.krl, config_.joint_int, o.joint);
  if (config_.fault_code_int > 0) set_krl_int(c.krl, config_.fault_code_int, static_cast<std::int32_t>(o.fault_code));
}

void ShimProcessor::log_row(const Measurement& m) {
  if (!log_) {
    calibration::LogHeader h;
    h.robot = "lwr4";
    // The KRC's float period (0.001f is 1.0000000475e-3) to whole microseconds: the replay
    // compares it with the detector's sample time.
    h.control_period_s = std::round(static_cast<double>(m.desired_msr_sample_time) * 1e6) / 1e6;
    h.dof = kJoints;
    h.has_tau_s = true;
    std::string gains;
    for (int j = 0; j < kJoints; ++j) gains += (j ? "," : "") + std::to_string(config_.parameters.observer_gain[j]);
    h.metadata = {{"source", "tauguard-fri-shim"},
                  {"tau_m", std::string(commanded_torque_name(config_.commanded_torque)) +
                                (config_.commanded_torque == CommandedTorque::kSensor ? " (msrJntTrq)" : " (gravity)")},
                  {"observer_gain", gains}};
    log_ = std::make_unique<calibration::LogWriter>(config_.log_file, h);
    log_period_ = h.control_period_s;
    log_first_seq_ = sequence_.extended();
  }
  double q[kJoints], tm[kJoints], ts[kJoints];
  for (int j = 0; j < kJoints; ++j) {
    q[j] = m.msr_jnt_pos[j];
    ts[j] = m.msr_jnt_trq[j];
    tm[j] = config_.commanded_torque == CommandedTorque::kSensor ? m.msr_jnt_trq[j] : m.gravity[j];
  }
  // Time from the sequence count (the float timestamp has only 61 us resolution after 1000 s).
  log_->row(static_cast<double>(sequence_.extended() - log_first_seq_) * log_period_, q, tm, ts);
}

}  // namespace tauguard::fri
