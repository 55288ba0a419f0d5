#include "tauguard/hal/fri/measurement_codec.hpp"

#include <cmath>

#include "tauguard/hal/fri/little_endian.hpp"

namespace tauguard::fri {
namespace {

// Every float of the measurement datagram, by wire offset: the finiteness check runs over
// this table so that no field can be forgotten.
struct FloatField {
  const char* name;
  std::size_t offset;
  int count;
};
constexpr FloatField kFloatFields[] = {
    {"realData", off::kKrlReal, kKrlValues},
    {"timestamp", off::kTimestamp, 1},
    {"desiredMsrSampleTime", off::kDesiredMsrSampleTime, 1},
    {"desiredCmdSampleTime", off::kDesiredCmdSampleTime, 1},
    {"safetyLimits", off::kSafetyLimits, 1},
    {"answerRate", off::kAnswerRate, 1},
    {"latency", off::kLatency, 1},
    {"jitter", off::kJitter, 1},
    {"missRate", off::kMissRate, 1},
    {"temperature", off::kTemperature, kJoints},
    {"msrJntPos", off::kMsrJntPos, kJoints},
    {"msrCartPos", off::kMsrCartPos, 12},
    {"cmdJntPos", off::kCmdJntPos, kJoints},
    {"cmdJntPosFriOffset", off::kCmdJntPosFriOffset, kJoints},
    {"cmdCartPos", off::kCmdCartPos, 12},
    {"cmdCartPosFriOffset", off::kCmdCartPosFriOffset, 12},
    {"msrJntTrq", off::kMsrJntTrq, kJoints},
    {"estExtJntTrq", off::kEstExtJntTrq, kJoints},
    {"estExtTcpFT", off::kEstExtTcpFT, 6},
    {"jacobian", off::kJacobian, 6 * kJoints},
    {"massMatrix", off::kMassMatrix, kJoints * kJoints},
    {"gravity", off::kGravity, kJoints},
};

template <int N>
void load_array(const std::uint8_t* d, std::size_t offset, float (&v)[N]) {
  for (int i = 0; i < N; ++i) v[i] = load_f32(d + offset + 4 * static_cast<std::size_t>(i));
}
template <int N>
void store_array(std::uint8_t* d, std::size_t offset, const float (&v)[N]) {
  for (int i = 0; i < N; ++i) store_f32(d + offset + 4 * static_cast<std::size_t>(i), v[i]);
}

void decode(const std::uint8_t* d, Measurement& m) {
  m.head = {load_u16(d + off::kSendSeq), load_u16(d + off::kReflSeq), load_u16(d + off::kPacketSize),
            load_u16(d + off::kDatagramId)};
  load_array(d, off::kKrlReal, m.krl.real_data);
  for (int i = 0; i < kKrlValues; ++i) m.krl.int_data[i] = load_i32(d + off::kKrlInt + 4 * static_cast<std::size_t>(i));
  m.krl.bool_data = load_u16(d + off::kKrlBool);
  m.krl.fill = load_u16(d + off::kKrlFill);
  m.timestamp = load_f32(d + off::kTimestamp);
  m.state = load_u16(d + off::kState);
  m.quality = load_u16(d + off::kQuality);
  m.desired_msr_sample_time = load_f32(d + off::kDesiredMsrSampleTime);
  m.desired_cmd_sample_time = load_f32(d + off::kDesiredCmdSampleTime);
  m.safety_limits = load_f32(d + off::kSafetyLimits);
  m.answer_rate = load_f32(d + off::kAnswerRate);
  m.latency = load_f32(d + off::kLatency);
  m.jitter = load_f32(d + off::kJitter);
  m.miss_rate = load_f32(d + off::kMissRate);
  m.miss_counter = load_u32(d + off::kMissCounter);
  m.power = load_u16(d + off::kPower);
  m.control = load_u16(d + off::kControl);
  m.error = load_u16(d + off::kError);
  m.warning = load_u16(d + off::kWarning);
  load_array(d, off::kTemperature, m.temperature);
  load_array(d, off::kMsrJntPos, m.msr_jnt_pos);
  load_array(d, off::kMsrCartPos, m.msr_cart_pos);
  load_array(d, off::kCmdJntPos, m.cmd_jnt_pos);
  load_array(d, off::kCmdJntPosFriOffset, m.cmd_jnt_pos_fri_offset);
  load_array(d, off::kCmdCartPos, m.cmd_cart_pos);
  load_array(d, off::kCmdCartPosFriOffset, m.cmd_cart_pos_fri_offset);
  load_array(d, off::kMsrJntTrq, m.msr_jnt_trq);
  load_array(d, off::kEstExtJntTrq, m.est_ext_jnt_trq);
  load_array(d, off::kEstExtTcpFT, m.est_ext_tcp_ft);
  load_array(d, off::kJacobian, m.jacobian);
  load_array(d, off::kMassMatrix, m.mass_matrix);
  load_array(d, off::kGravity, m.gravity);
}

ParseResult fail(Rejection r, const char* field, int index = -1) { return ParseResult{r, field, index}; }

// |v[i]| <= bound[i] for every joint (written so that a NaN would fail too).
template <int N>
int first_above(const float (&v)[N], const float (&bound)[N]) {
  for (int i = 0; i < N; ++i) {
    if (!(std::fabs(v[i]) <= bound[i])) return i;
  }
  return -1;
}

// A 3x4 frame, row-major: rotation elements within rotation_max, positions within reach.
// `offset` frames (cmdCartPosFriOffset) are checked the same way: the KRC sends a frame.
int bad_frame_element(const float (&f)[12], const PlausibleRanges& r) {
  for (int i = 0; i < 12; ++i) {
    const bool position = i % 4 == 3;
    if (!(std::fabs(f[i]) <= (position ? r.reach_m : r.rotation_max))) return i;
  }
  return -1;
}

bool sample_time_ok(float t, const PlausibleRanges& r) { return t >= r.sample_time_min && t <= r.sample_time_max; }

ParseResult validate(const Measurement& m, const PlausibleRanges& r) {
  if (m.state > static_cast<std::uint16_t>(FriState::kCommand)) return fail(Rejection::kBadState, "state");
  if (m.quality > static_cast<std::uint16_t>(FriQuality::kPerfect)) return fail(Rejection::kBadQuality, "quality");
  if (m.control > static_cast<std::uint16_t>(FriControl::kJointImpedance)) {
    return fail(Rejection::kBadControlMode, "control");
  }
  if (!sample_time_ok(m.desired_msr_sample_time, r)) return fail(Rejection::kBadSampleTime, "desiredMsrSampleTime");
  if (!sample_time_ok(m.desired_cmd_sample_time, r)) return fail(Rejection::kBadSampleTime, "desiredCmdSampleTime");
  for (int j = 0; j < kJoints; ++j) {
    if (!(m.msr_jnt_pos[j] >= r.position_min[j] && m.msr_jnt_pos[j] <= r.position_max[j])) {
      return fail(Rejection::kJointPositionOutOfRange, "msrJntPos", j);
    }
  }
  for (int j = 0; j < kJoints; ++j) {
    const float c = m.cmd_jnt_pos[j] + m.cmd_jnt_pos_fri_offset[j];
    if (!(c >= r.position_min[j] && c <= r.position_max[j])) {
      return fail(Rejection::kCommandedPositionOutOfRange, "cmdJntPos+cmdJntPosFriOffset", j);
    }
  }
  if (const int j = first_above(m.msr_jnt_trq, r.torque_max); j >= 0) {
    return fail(Rejection::kJointTorqueOutOfRange, "msrJntTrq", j);
  }
  if (const int j = first_above(m.est_ext_jnt_trq, r.external_torque_max); j >= 0) {
    return fail(Rejection::kExternalTorqueOutOfRange, "estExtJntTrq", j);
  }
  if (const int j = first_above(m.gravity, r.torque_max); j >= 0) {
    return fail(Rejection::kGravityOutOfRange, "gravity", j);
  }
  for (int i = 0; i < kJoints * kJoints; ++i) {
    const bool diagonal = i % (kJoints + 1) == 0;
    const float v = m.mass_matrix[i];
    if (!(std::fabs(v) <= r.mass_max) || (diagonal && !(v > 0.0f))) {
      return fail(Rejection::kMassMatrixImplausible, "massMatrix", i);
    }
  }
  if (const int i = bad_frame_element(m.msr_cart_pos, r); i >= 0) return fail(Rejection::kCartesianOutOfRange, "msrCartPos", i);
  if (const int i = bad_frame_element(m.cmd_cart_pos, r); i >= 0) return fail(Rejection::kCartesianOutOfRange, "cmdCartPos", i);
  return {};
}

}  // namespace

ParseResult parse_measurement(const std::uint8_t* data, std::size_t size, const PlausibleRanges& ranges,
                              Measurement& out) {
  if (data == nullptr || size < kMeasurementSize) return fail(Rejection::kTruncated, "datagram");
  if (size > kMeasurementSize) return fail(Rejection::kOversized, "datagram");
  if (load_u16(data + off::kDatagramId) != kMeasurementId) return fail(Rejection::kWrongDatagramId, "datagramId");
  if (load_u16(data + off::kPacketSize) != kMeasurementSize) return fail(Rejection::kWrongPacketSize, "packetSize");
  decode(data, out);
  for (const FloatField& f : kFloatFields) {
    for (int i = 0; i < f.count; ++i) {
      if (!std::isfinite(load_f32(data + f.offset + 4 * static_cast<std::size_t>(i)))) {
        return fail(Rejection::kNonFinite, f.name, f.count > 1 ? i : -1);
      }
    }
  }
  return validate(out, ranges);
}

void encode_measurement(const Measurement& m, std::uint8_t* d) {
  store_u16(d + off::kSendSeq, m.head.send_seq);
  store_u16(d + off::kReflSeq, m.head.refl_seq);
  store_u16(d + off::kPacketSize, m.head.packet_size);
  store_u16(d + off::kDatagramId, m.head.datagram_id);
  store_array(d, off::kKrlReal, m.krl.real_data);
  for (int i = 0; i < kKrlValues; ++i) store_i32(d + off::kKrlInt + 4 * static_cast<std::size_t>(i), m.krl.int_data[i]);
  store_u16(d + off::kKrlBool, m.krl.bool_data);
  store_u16(d + off::kKrlFill, m.krl.fill);
  store_f32(d + off::kTimestamp, m.timestamp);
  store_u16(d + off::kState, m.state);
  store_u16(d + off::kQuality, m.quality);
  store_f32(d + off::kDesiredMsrSampleTime, m.desired_msr_sample_time);
  store_f32(d + off::kDesiredCmdSampleTime, m.desired_cmd_sample_time);
  store_f32(d + off::kSafetyLimits, m.safety_limits);
  store_f32(d + off::kAnswerRate, m.answer_rate);
  store_f32(d + off::kLatency, m.latency);
  store_f32(d + off::kJitter, m.jitter);
  store_f32(d + off::kMissRate, m.miss_rate);
  store_u32(d + off::kMissCounter, m.miss_counter);
  store_u16(d + off::kPower, m.power);
  store_u16(d + off::kControl, m.control);
  store_u16(d + off::kError, m.error);
  store_u16(d + off::kWarning, m.warning);
  store_array(d, off::kTemperature, m.temperature);
  store_array(d, off::kMsrJntPos, m.msr_jnt_pos);
  store_array(d, off::kMsrCartPos, m.msr_cart_pos);
  store_array(d, off::kCmdJntPos, m.cmd_jnt_pos);
  store_array(d, off::kCmdJntPosFriOffset, m.cmd_jnt_pos_fri_offset);
  store_array(d, off::kCmdCartPos, m.cmd_cart_pos);
  store_array(d, off::kCmdCartPosFriOffset, m.cmd_cart_pos_fri_offset);
  store_array(d, off::kMsrJntTrq, m.msr_jnt_trq);
  store_array(d, off::kEstExtJntTrq, m.est_ext_jnt_trq);
  store_array(d, off::kEstExtTcpFT, m.est_ext_tcp_ft);
  store_array(d, off::kJacobian, m.jacobian);
  store_array(d, off::kMassMatrix, m.mass_matrix);
  store_array(d, off::kGravity, m.gravity);
}

}  // namespace tauguard::fri
