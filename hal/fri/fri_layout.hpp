// The LWR-generation FRI datagram layout (../shared/reference/fri-lwr-protocol.md): sizes,
// identifiers, byte offsets and enumerations. Written from that specification; no vendor
// header is used. Offsets are from the start of the datagram; every field is little-endian.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tauguard::fri {

inline constexpr int kJoints = 7;
inline constexpr int kKrlValues = 16;  // realData, intData, boolData bits

inline constexpr std::size_t kMeasurementSize = 916;
inline constexpr std::size_t kCommandSize = 376;
inline constexpr std::uint16_t kMeasurementId = 0x2006;
inline constexpr std::uint16_t kCommandId = 0x1005;

// Header and KRL block (both directions).
namespace off {
inline constexpr std::size_t kSendSeq = 0, kReflSeq = 2, kPacketSize = 4, kDatagramId = 6;
inline constexpr std::size_t kKrlReal = 8, kKrlInt = 72, kKrlBool = 136, kKrlFill = 138;
// Measurement: interface state.
inline constexpr std::size_t kTimestamp = 140, kState = 144, kQuality = 146, kDesiredMsrSampleTime = 148,
                             kDesiredCmdSampleTime = 152, kSafetyLimits = 156, kAnswerRate = 160, kLatency = 164,
                             kJitter = 168, kMissRate = 172, kMissCounter = 176;
// Measurement: robot state.
inline constexpr std::size_t kPower = 180, kControl = 182, kError = 184, kWarning = 186, kTemperature = 188;
// Measurement: measured data.
inline constexpr std::size_t kMsrJntPos = 216, kMsrCartPos = 244, kCmdJntPos = 292, kCmdJntPosFriOffset = 320,
                             kCmdCartPos = 348, kCmdCartPosFriOffset = 396, kMsrJntTrq = 444, kEstExtJntTrq = 472,
                             kEstExtTcpFT = 500, kJacobian = 524, kMassMatrix = 692, kGravity = 888;
// Command block.
inline constexpr std::size_t kCmdFlags = 140, kJntPos = 144, kCartPos = 172, kAddJntTrq = 220, kAddTcpFT = 248,
                             kJntStiffness = 272, kJntDamping = 300, kCartStiffness = 328, kCartDamping = 352;
}  // namespace off

static_assert(off::kGravity + 4 * kJoints == kMeasurementSize, "measurement layout must add up to 916 bytes");
static_assert(off::kCartDamping + 4 * 6 == kCommandSize, "command layout must add up to 376 bytes");

// Command flag bits (cmdFlags).
inline constexpr std::uint32_t kCmdJntPos = 0x0001, kCmdJntTrq = 0x0004, kCmdJntStiff = 0x0010,
                               kCmdJntDamp = 0x0020, kCmdCartPos = 0x0100, kCmdTcpFT = 0x0400,
                               kCmdCartStiff = 0x1000, kCmdCartDamp = 0x2000;

enum class FriState : std::uint16_t { kOff = 0, kMonitor = 1, kCommand = 2 };
enum class FriQuality : std::uint16_t { kUnacceptable = 0, kBad = 1, kOk = 2, kPerfect = 3 };
enum class FriControl : std::uint16_t { kOther = 0, kPosition = 1, kCartImpedance = 2, kJointImpedance = 3 };

inline constexpr std::uint16_t kAllDrivesPowered = 0x7F;  // one bit per drive

}  // namespace tauguard::fri
