// Continuity of the KRC's sendSeqCount (16 bits, wraps 65535 -> 0).
//
//   next (last + 1, modulo 2^16)       accepted
//   the same again                     rejected, kSequenceRepeat (duplicate)
//   behind (last - 32767 .. last - 1)  rejected, kSequenceBackward (reordered or replayed)
//   ahead by 2 .. 32768                rejected, kSequenceJump; the value is remembered, and
//                                      if the next datagram continues from it, that one is
//                                      accepted and the tracker follows (datagrams were
//                                      really lost). A single inserted datagram with a bogus
//                                      counter is thus rejected without derailing the stream.
//
// A datagram rejected for its content goes to step_over() instead of observe().
//
// The 32-bit extended count of accepted datagrams (unwrapped, gaps included) is what the
// shim gives the detector as Input::sequence: after a loss the detector sees the gap and
// raises its own kFaultSequenceJump, as for any other source.
#pragma once

#include <cstdint>

#include "tauguard/hal/fri/rejection.hpp"

namespace tauguard::fri {

class SequenceTracker {
 public:
  Rejection observe(std::uint16_t seq) {
    if (!started_) {
      started_ = true;
      last_ = seq;
      extended_ = seq;
      return Rejection::kNone;
    }
    const auto ahead = static_cast<std::uint16_t>(seq - last_);
    if (ahead == 1) return follow(seq, 1);
    if (has_candidate_ && static_cast<std::uint16_t>(seq - candidate_) == 1) {
      lost_ += static_cast<std::uint16_t>(candidate_ - last_ - 1);  // those before the candidate
      return follow(seq, static_cast<std::uint32_t>(static_cast<std::uint16_t>(seq - last_)));
    }
    if (ahead == 0) return Rejection::kSequenceRepeat;
    if (ahead > 0x8000u) return Rejection::kSequenceBackward;
    candidate_ = seq;
    has_candidate_ = true;
    return Rejection::kSequenceJump;
  }

  // For a datagram that is rejected for its content: its counter is not trusted to start,
  // resynchronise or jump the tracking, but if it is exactly the next one the tracker steps
  // over it, so that the datagram after it continues the sequence (one loss, not two).
  void step_over(std::uint16_t seq) {
    if (started_ && static_cast<std::uint16_t>(seq - last_) == 1) follow(seq, 1);
  }

  bool started() const { return started_; }
  std::uint16_t last() const { return last_; }
  std::uint32_t extended() const { return extended_; }  // of the last accepted datagram
  std::uint64_t lost() const { return lost_; }          // counts skipped over by resyncs

 private:
  Rejection follow(std::uint16_t seq, std::uint32_t step) {
    last_ = seq;
    extended_ += step;
    has_candidate_ = false;
    return Rejection::kNone;
  }

  bool started_ = false;
  bool has_candidate_ = false;
  std::uint16_t last_ = 0;
  std::uint16_t candidate_ = 0;
  std::uint32_t extended_ = 0;
  std::uint64_t lost_ = 0;
};

}  // namespace tauguard::fri
