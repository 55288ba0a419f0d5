// Why a datagram was not accepted: every check of the codec and of the sequence tracker
// has its own named reason, and RejectionCounters counts each one (the shim prints them).
#pragma once

#include <cstdint>

namespace tauguard::fri {

enum class Rejection : std::uint8_t {
  kNone = 0,                    // accepted
  // Framing (the shim does not answer these: they are not a KRC's measurement).
  kTruncated,                   // shorter than 916 bytes
  kOversized,                   // longer than 916 bytes
  kWrongDatagramId,             // datagramId != 0x2006
  kWrongPacketSize,             // packetSize field != 916
  // Content (answered, with the fault flag raised; the data never reaches the detector).
  kNonFinite,                   // a float field is NaN or infinite
  kBadState,                    // FRI_STATE not OFF/MON/CMD
  kBadQuality,                  // FRI_QUALITY not 0..3
  kBadControlMode,              // FRI_CTRL not 0..3
  kBadSampleTime,               // desired sample times outside [1 ms, 100 ms] (with tolerance)
  kJointPositionOutOfRange,     // msrJntPos beyond the joint limits plus margin
  kCommandedPositionOutOfRange, // cmdJntPos + cmdJntPosFriOffset beyond the limits plus margin
  kJointTorqueOutOfRange,       // |msrJntTrq| above its bound
  kExternalTorqueOutOfRange,    // |estExtJntTrq| above its bound
  kGravityOutOfRange,           // |gravity| above its bound
  kMassMatrixImplausible,       // diagonal not positive, or an element above its bound
  kCartesianOutOfRange,         // a frame's rotation element beyond 1, or its position beyond reach
  // Sequence (sendSeqCount continuity).
  kSequenceRepeat,              // the same sendSeqCount again (duplicate)
  kSequenceBackward,            // older than the last accepted one (reordered or replayed)
  kSequenceJump,                // ahead by more than one (loss or insertion); see sequence_tracker.hpp
  kCount
};
inline constexpr int kNumRejections = static_cast<int>(Rejection::kCount);

// snake_case name for logs and the shim's counters ("truncated", "non_finite", ...).
const char* rejection_name(Rejection r);

// Framing rejections get no reply; content and sequence rejections are answered.
constexpr bool is_framing_rejection(Rejection r) {
  return r == Rejection::kTruncated || r == Rejection::kOversized || r == Rejection::kWrongDatagramId ||
         r == Rejection::kWrongPacketSize;
}

struct RejectionCounters {
  std::uint64_t accepted = 0;
  std::uint64_t count[kNumRejections] = {};  // index by Rejection; count[kNone] stays 0

  void add(Rejection r) {
    if (r == Rejection::kNone) {
      ++accepted;
    } else {
      ++count[static_cast<int>(r)];
    }
  }
  std::uint64_t rejected() const {
    std::uint64_t n = 0;
    for (int i = 1; i < kNumRejections; ++i) n += count[i];
    return n;
  }
  std::uint64_t of(Rejection r) const { return count[static_cast<int>(r)]; }
};

}  // namespace tauguard::fri
