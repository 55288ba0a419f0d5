// The CAN joint-module protocol (docs/can-protocol.md): identifiers, frame layouts,
// scaling, and the black-channel safety layer (IEC 61784-3) every frame carries.
//
// Every frame is a classic 8-byte frame with an 11-bit identifier:
//   bytes 0..4  the frame's data (layout per kind below), integers little-endian
//   byte  5     sequence counter: the low 8 bits of the cycle the frame belongs to
//   bytes 6..7  CRC-16 (crc16.hpp), big-endian, over: identifier (2 bytes, big-endian),
//               the sender's 16-bit safety address (not transmitted), bytes 0..5
// The safety address is configured on both sides at commissioning (like PROFIsafe's
// F-address): a frame sent by the wrong node, or under the wrong identifier, fails the
// CRC even when its layout and counter are right.
//
// Plain, allocation-free code: it builds for the MCU (tests/hal/check_can_mcu.cmake).
#pragma once

#include <cstdint>

#include "tauguard/hal/can/can_frame.hpp"

namespace tauguard::hal::can {

// Identifiers: lower is higher bus priority, so the stop broadcast wins arbitration.
inline constexpr std::uint16_t kIdStop = 0x010;          // safety co-processor: stop / collision
inline constexpr std::uint16_t kIdSync = 0x080;          // safety co-processor: cycle sync
inline constexpr std::uint16_t kIdPositionBase = 0x100;  // + joint: position and status
inline constexpr std::uint16_t kIdTorqueBase = 0x180;    // + joint: torques and status
inline constexpr int kMaxJointIds = 16;                  // joints 0..15 have identifiers

inline constexpr int kSequenceByte = 5;
inline constexpr int kCrcByte = 6;
inline constexpr int kFrameBytes = 8;

// Scaling of the raw values (two's complement):
//   position    int32, Q28 rad: resolution 2^-28 rad = 3.7e-9 rad, range [-8, 8) rad (the
//               detector's Angle format, so the fixed-point build takes it unchanged)
//   torques     int16, Q7 N m: resolution 1/128 N m = 7.8 mN m, range [-256, 256) N m
inline constexpr int kPositionFrac = 28;
inline constexpr int kTorqueFrac = 7;

// Module status (byte 4 of the joint frames). Any of the fault bits, or any reserved bit,
// is a module fault for the receiver.
enum ModuleStatus : std::uint8_t {
  kStatusModuleFault = 1u << 0,        // the module's own self-test failed
  kStatusPositionSensorFault = 1u << 1,
  kStatusTorqueSensorFault = 1u << 2,
  kStatusPowerStageFault = 1u << 3,
  kStatusBrakeReleased = 1u << 4,      // information only
};
inline constexpr std::uint8_t kStatusFaultMask = 0x0F;
inline constexpr std::uint8_t kStatusReservedMask = 0xE0;

// Stop broadcast flags (byte 0 of the stop frame).
enum StopFlags : std::uint8_t {
  kStopAsserted = 1u << 0,  // the safe output is asserted: brake / stop now
  kStopCollision = 1u << 1, // because of a detected collision
  kStopFault = 1u << 2,     // because of a latched fault
};
inline constexpr std::uint8_t kNoLink = 0xFF;

enum class FrameKind : std::uint8_t { kStop, kSync, kPosition, kTorque, kUnknown };

// What an identifier is, and for joint frames which joint (else -1).
FrameKind classify(std::uint16_t id, int& joint);

std::uint16_t position_id(int joint);
std::uint16_t torque_id(int joint);

// The safety layer: seal() fills byte 5 (sequence) and bytes 6..7 (CRC) and sets DLC 8;
// crc_matches() recomputes the CRC with the expected sender's address.
std::uint16_t frame_crc(std::uint16_t id, std::uint16_t source_address, const std::uint8_t* data6);
void seal(CanFrame& frame, std::uint8_t sequence, std::uint16_t source_address);
bool crc_matches(const CanFrame& frame, std::uint16_t source_address);
inline std::uint8_t sequence_of(const CanFrame& frame) { return frame.data[kSequenceByte]; }

struct PositionData {
  std::int32_t q = 0;  // Q28 rad
  std::uint8_t status = 0;
};
struct TorqueData {
  std::int16_t tau_s = 0;  // joint torque sensor, Q7 N m
  std::int16_t tau_m = 0;  // motor torque (link side, from the current and the motor constant), Q7 N m
  std::uint8_t status = 0;
};
struct StopData {
  std::uint8_t flags = 0;     // StopFlags
  std::uint8_t link = kNoLink;  // colliding link (0-based joint index), kNoLink if none
  std::uint32_t fault = 0;    // 24 bits: detector faults (bits 0..7), HAL fault classes (8..23)
};

CanFrame encode_sync(std::uint32_t cycle, std::uint16_t source_address);
CanFrame encode_position(int joint, std::uint32_t cycle, const PositionData& d, std::uint16_t source_address);
CanFrame encode_torque(int joint, std::uint32_t cycle, const TorqueData& d, std::uint16_t source_address);
CanFrame encode_stop(std::uint32_t cycle, const StopData& d, std::uint16_t source_address);

// Decoders read the layout only: call them after the safety checks passed.
std::uint32_t decode_sync(const CanFrame& f);
PositionData decode_position(const CanFrame& f);
TorqueData decode_torque(const CanFrame& f);
StopData decode_stop(const CanFrame& f);

}  // namespace tauguard::hal::can
