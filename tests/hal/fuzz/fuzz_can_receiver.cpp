// libFuzzer target for the CAN frame decoding path of the safety co-processor (hal/can/):
// the fuzzer's bytes are a script of bus events for a 3-joint receiver, one fixed-size
// record each (so that a mutation of one byte changes one event): begin a cycle, deliver a
// raw frame, deliver a frame a module sealed (with fuzzed joint, counter, sender address,
// payload, and optionally one bit flipped after sealing), end the cycle. Besides "no crash,
// no undefined behaviour" (ASan, UBSan) it checks the receiver's promises for every cycle:
//   - a cycle with a fault code hands on the last good sample unchanged;
//   - a clean cycle delivers the cycle it began, had exactly one frame of each kind per
//     joint that passed the CRC with that joint's own address, under that cycle's counter,
//     in time, and every joint's values are that frame's: no payload that failed a check
//     reaches the sample.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "tauguard/hal/can/cycle_receiver.hpp"
#include "tauguard/hal/can/protocol.hpp"
#include "fuzz_can_script.hpp"

namespace {

using namespace tauguard::hal::can;
using namespace tauguard::hal::can::fuzz;

// What the harness saw this cycle: the frames that should have been taken, per joint and
// kind (the receiver takes at most one of each; a second one is a fault).
struct Seen {
  int position[kJoints] = {}, torque[kJoints] = {};  // how many
  PositionData pos[kJoints];
  TorqueData tq[kJoints];
};

bool valid_for_cycle(const CanFrame& f, std::uint32_t cycle, std::uint64_t start, int& joint, FrameKind& kind) {
  kind = classify(f.id, joint);
  if (f.error != 0 || (kind != FrameKind::kPosition && kind != FrameKind::kTorque) || joint >= kJoints) return false;
  return f.dlc == kFrameBytes && crc_matches(f, kAddress[joint]) && f.timestamp_us >= start &&
         f.timestamp_us - start <= kDeadlineUs && sequence_of(f) == static_cast<std::uint8_t>(cycle);
}

std::int32_t i32(const std::uint8_t* d) {
  return static_cast<std::int32_t>(std::uint32_t{d[0]} << 24 | std::uint32_t{d[1]} << 16 | std::uint32_t{d[2]} << 8 | d[3]);
}
std::int16_t i16(const std::uint8_t* d) { return static_cast<std::int16_t>(d[0] << 8 | d[1]); }

CanFrame frame_of(const Record& r, std::uint32_t cycle) {
  CanFrame f;
  if (r.op % 4 == kOpRawFrame) {  // any identifier, length, bytes, error bits
    f.id = static_cast<std::uint16_t>((r.sel << 8 | r.extra) & kMaxStandardId);
    f.dlc = static_cast<std::uint8_t>((r.op >> 4) % 9);
    std::memcpy(f.data, r.payload, sizeof f.data);
    f.error = (r.op & 0x08) ? r.payload[0] : 0;
    return f;
  }
  const int joint = r.sel % 4;  // joint 3 does not exist in this configuration
  const std::uint32_t for_cycle = cycle + static_cast<std::uint32_t>((r.sel >> 2) % 3) - 1u;  // last, this, next
  const std::uint16_t address =
      (r.sel & 0x20) ? static_cast<std::uint16_t>(0x1200 + (r.extra & 7)) : kAddress[joint % kJoints];
  const std::uint8_t status_mask = (r.sel & 0x80) ? 0xFF : kStatusBrakeReleased;
  if (r.sel & 0x40) {
    f = encode_position(joint, for_cycle, {i32(r.payload), static_cast<std::uint8_t>(r.payload[4] & status_mask)}, address);
  } else {
    f = encode_torque(joint, for_cycle,
                      {i16(r.payload), i16(r.payload + 2), static_cast<std::uint8_t>(r.payload[4] & status_mask)}, address);
  }
  if (r.extra & 0x08) {  // corruption after sealing: one bit of data or identifier flipped
    const int bit = r.payload[5] % (64 + 11);
    if (bit < 64) {
      f.data[bit / 8] = static_cast<std::uint8_t>(f.data[bit / 8] ^ (1u << (bit % 8)));
    } else {
      f.id = static_cast<std::uint16_t>(f.id ^ (1u << (bit - 64)));
    }
  }
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ReceiverConfig cfg;
  cfg.joints = kJoints;
  for (int j = 0; j < kJoints; ++j) cfg.module_address[j] = kAddress[j];
  cfg.deadline_us = kDeadlineUs;
  CycleReceiver rx(cfg);
  JointSample good{};  // what the receiver must hand on after a faulty cycle
  Seen seen;
  std::uint32_t cycle = 0;
  std::uint64_t start = 0, now = 0;
  bool open = false;
  int clean_cycles = 0;
  for (std::size_t at = 0; at + kRecordBytes <= size; at += kRecordBytes) {
    const Record r = read_record(data + at);
    switch (r.op % 4) {
      case kOpBegin:  // the co-processor sends the sync of the next cycle
        ++cycle;
        now += 1000;
        start = now;
        rx.begin_cycle(cycle, start);
        seen = Seen{};
        open = true;
        break;
      case kOpRawFrame:
      case kOpSealedFrame: {
        CanFrame f = frame_of(r, cycle);
        now += r.time * 4u;  // time passes: up to about 1 ms per frame
        f.timestamp_us = now;
        int joint = -1;
        FrameKind kind = FrameKind::kUnknown;
        if (open && valid_for_cycle(f, cycle, start, joint, kind)) {
          if (kind == FrameKind::kPosition) {
            ++seen.position[joint];
            seen.pos[joint] = decode_position(f);
          } else {
            ++seen.torque[joint];
            seen.tq[joint] = decode_torque(f);
          }
        }
        rx.accept(f);
        break;
      }
      case kOpEnd: {  // the deadline: the sample goes to the detector
        JointSample out;
        const std::uint32_t code = rx.end_cycle(out);
        if (code != 0) {
          if (std::memcmp(&out, &good, sizeof out) != 0) std::abort();  // a faulty cycle changed the sample
        } else {
          if (!open || out.cycle != cycle) std::abort();
          for (int j = 0; j < kJoints; ++j) {
            // Clean only with exactly one checked frame of each kind per joint: none is a loss,
            // two a repetition or insertion, and both are faults.
            if (seen.position[j] != 1 || seen.torque[j] != 1) std::abort();
            if (out.q[j] != seen.pos[j].q || out.tau_s[j] != seen.tq[j].tau_s || out.tau_m[j] != seen.tq[j].tau_m) {
              std::abort();  // a value that no checked frame carried
            }
          }
          good = out;
          ++clean_cycles;
        }
        open = false;
        break;
      }
    }
  }
  // TAUGUARD_FUZZ_TRACE set: how many cycles ended clean (ctest checks that the seed
  // reaches the payload check above).
  if (std::getenv("TAUGUARD_FUZZ_TRACE") != nullptr) std::fprintf(stderr, "clean cycles: %d\n", clean_cycles);
  return 0;
}
