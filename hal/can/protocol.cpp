#include "tauguard/hal/can/protocol.hpp"

#include "tauguard/hal/can/crc16.hpp"

namespace tauguard::hal::can {
namespace {

void put_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
void put_u32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint16_t get_u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t get_u32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(p[i]) << (8 * i);
  return v;
}

CanFrame frame_for(std::uint16_t id) {
  CanFrame f;
  f.id = id;
  f.dlc = kFrameBytes;
  return f;
}

}  // namespace

FrameKind classify(std::uint16_t id, int& joint) {
  joint = -1;
  if (id == kIdStop) return FrameKind::kStop;
  if (id == kIdSync) return FrameKind::kSync;
  if (id >= kIdPositionBase && id < kIdPositionBase + kMaxJointIds) {
    joint = id - kIdPositionBase;
    return FrameKind::kPosition;
  }
  if (id >= kIdTorqueBase && id < kIdTorqueBase + kMaxJointIds) {
    joint = id - kIdTorqueBase;
    return FrameKind::kTorque;
  }
  return FrameKind::kUnknown;
}

std::uint16_t position_id(int joint) { return static_cast<std::uint16_t>(kIdPositionBase + joint); }
std::uint16_t torque_id(int joint) { return static_cast<std::uint16_t>(kIdTorqueBase + joint); }

std::uint16_t frame_crc(std::uint16_t id, std::uint16_t source_address, const std::uint8_t* data6) {
  const std::uint8_t header[4] = {static_cast<std::uint8_t>(id >> 8), static_cast<std::uint8_t>(id),
                                  static_cast<std::uint8_t>(source_address >> 8),
                                  static_cast<std::uint8_t>(source_address)};
  std::uint16_t reg = crc16_update(kCrcInit, header, 4);
  reg = crc16_update(reg, data6, kCrcByte);
  return crc16_finish(reg);
}

void seal(CanFrame& frame, std::uint8_t sequence, std::uint16_t source_address) {
  frame.dlc = kFrameBytes;
  frame.data[kSequenceByte] = sequence;
  const std::uint16_t crc = frame_crc(frame.id, source_address, frame.data);
  frame.data[kCrcByte] = static_cast<std::uint8_t>(crc >> 8);
  frame.data[kCrcByte + 1] = static_cast<std::uint8_t>(crc);
}

bool crc_matches(const CanFrame& frame, std::uint16_t source_address) {
  if (frame.dlc != kFrameBytes) return false;
  const std::uint16_t got = static_cast<std::uint16_t>((frame.data[kCrcByte] << 8) | frame.data[kCrcByte + 1]);
  return got == frame_crc(frame.id, source_address, frame.data);
}

CanFrame encode_sync(std::uint32_t cycle, std::uint16_t source_address) {
  CanFrame f = frame_for(kIdSync);
  put_u32(f.data, cycle);
  seal(f, static_cast<std::uint8_t>(cycle), source_address);
  return f;
}

CanFrame encode_position(int joint, std::uint32_t cycle, const PositionData& d, std::uint16_t source_address) {
  CanFrame f = frame_for(position_id(joint));
  put_u32(f.data, static_cast<std::uint32_t>(d.q));
  f.data[4] = d.status;
  seal(f, static_cast<std::uint8_t>(cycle), source_address);
  return f;
}

CanFrame encode_torque(int joint, std::uint32_t cycle, const TorqueData& d, std::uint16_t source_address) {
  CanFrame f = frame_for(torque_id(joint));
  put_u16(f.data, static_cast<std::uint16_t>(d.tau_s));
  put_u16(f.data + 2, static_cast<std::uint16_t>(d.tau_m));
  f.data[4] = d.status;
  seal(f, static_cast<std::uint8_t>(cycle), source_address);
  return f;
}

CanFrame encode_stop(std::uint32_t cycle, const StopData& d, std::uint16_t source_address) {
  CanFrame f = frame_for(kIdStop);
  f.data[0] = d.flags;
  f.data[1] = d.link;
  f.data[2] = static_cast<std::uint8_t>(d.fault);
  f.data[3] = static_cast<std::uint8_t>(d.fault >> 8);
  f.data[4] = static_cast<std::uint8_t>(d.fault >> 16);
  seal(f, static_cast<std::uint8_t>(cycle), source_address);
  return f;
}

std::uint32_t decode_sync(const CanFrame& f) { return get_u32(f.data); }

PositionData decode_position(const CanFrame& f) {
  PositionData d;
  d.q = static_cast<std::int32_t>(get_u32(f.data));
  d.status = f.data[4];
  return d;
}

TorqueData decode_torque(const CanFrame& f) {
  TorqueData d;
  d.tau_s = static_cast<std::int16_t>(get_u16(f.data));
  d.tau_m = static_cast<std::int16_t>(get_u16(f.data + 2));
  d.status = f.data[4];
  return d;
}

StopData decode_stop(const CanFrame& f) {
  StopData d;
  d.flags = f.data[0];
  d.link = f.data[1];
  d.fault = static_cast<std::uint32_t>(f.data[2]) | (static_cast<std::uint32_t>(f.data[3]) << 8) |
            (static_cast<std::uint32_t>(f.data[4]) << 16);
  return d;
}

}  // namespace tauguard::hal::can
