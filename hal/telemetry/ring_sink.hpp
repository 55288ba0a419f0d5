// A TelemetrySink (hal/interfaces/telemetry_sink.hpp) that any target can use: a
// fixed-capacity ring of records between the cycle loop, which publishes one per cycle, and
// whatever drains it outside the cycle (a UART writer in the idle loop, a logging thread, a
// test). publish() never waits: with the ring full the new record is dropped and counted,
// so a slow reader can lose telemetry but never delay the safe output.
//
// Plain, allocation-free code with statically sized storage: it builds for the MCU.
// Single producer, single consumer, one thread (or the consumer in the producer's idle
// time); it is not an interrupt-safe or lock-free queue.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tauguard::hal {

template <class Record, std::size_t Capacity>
class RingSink {
  static_assert(Capacity > 0, "a ring needs room for one record");

 public:
  bool publish(const Record& r) {
    if (count_ == Capacity) {
      ++dropped_;
      return false;
    }
    slots_[(head_ + count_) % Capacity] = r;
    ++count_;
    ++published_;
    return true;
  }

  // The oldest record, removed; false when the ring is empty.
  bool pop(Record& out) {
    if (count_ == 0) return false;
    out = slots_[head_];
    head_ = (head_ + 1) % Capacity;
    --count_;
    return true;
  }

  std::size_t size() const { return count_; }
  static constexpr std::size_t capacity() { return Capacity; }
  std::uint64_t published() const { return published_; }  // records taken
  std::uint64_t dropped() const { return dropped_; }      // records refused (ring full)

 private:
  Record slots_[Capacity] = {};
  std::size_t head_ = 0, count_ = 0;
  std::uint64_t published_ = 0, dropped_ = 0;
};

}  // namespace tauguard::hal
