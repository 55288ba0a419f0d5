// The script format of the CAN receiver's fuzz target (fuzz_can_receiver.cpp), shared with
// the program that writes its seed (make_can_seed.cpp): fixed-size records of
//   op, sel, extra, payload[8], time
// op % 4: begin a cycle, a raw frame, a frame a module sealed, end the cycle.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace tauguard::hal::can::fuzz {

inline constexpr int kJoints = 3;
inline constexpr std::uint32_t kDeadlineUs = 500;
inline constexpr std::uint16_t kAddress[kJoints] = {0x1201, 0x1202, 0x1203};

enum Op : std::uint8_t { kOpBegin = 0, kOpRawFrame = 1, kOpSealedFrame = 2, kOpEnd = 3 };

inline constexpr std::size_t kRecordBytes = 12;
struct Record {
  std::uint8_t op = 0;     // the event (op % 4); raw frames: DLC (op >> 4) % 9, error frame if bit 3
  std::uint8_t sel = 0;    // raw: identifier bits 8..10; sealed: joint (bits 0-1), cycle (bits 2-4:
                           // last, this, next), wrong sender (bit 5), position (bit 6), any status (bit 7)
  std::uint8_t extra = 0;  // raw: identifier bits 0..7; sealed: wrong sender's address (bits 0-2),
                           // flip one bit after sealing (bit 3)
  std::uint8_t payload[8] = {};  // raw: the data; sealed: q or tau_s, tau_m (big-endian), status,
                                 // the bit to flip (0..63 data, 64..74 identifier)
  std::uint8_t time = 0;   // microseconds / 4 since the previous event
};

inline Record read_record(const std::uint8_t* p) {
  Record r;
  r.op = p[0];
  r.sel = p[1];
  r.extra = p[2];
  std::memcpy(r.payload, p + 3, sizeof r.payload);
  r.time = p[11];
  return r;
}

inline void write_record(const Record& r, std::uint8_t* p) {
  p[0] = r.op;
  p[1] = r.sel;
  p[2] = r.extra;
  std::memcpy(p + 3, r.payload, sizeof r.payload);
  p[11] = r.time;
}

}  // namespace tauguard::hal::can::fuzz
