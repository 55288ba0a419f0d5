// The eight communication errors of IEC 61784-3 (5.5 "Communication errors"), injected by a
// faulty gateway between two in-process bus segments: the joint modules on one, the safety
// co-processor on the other. Sync and stop frames pass down unchanged; joint frames pass up,
// and an armed error hits one randomly chosen frame of the next cycle:
//
//   corruption           1 to 5 bits flipped in identifier, data or CRC (within the CRC's HD=6)
//   unintended repetition the frame delivered twice, in the same cycle or again in the next
//   incorrect sequence   the frame replaced by the same identifier's frame of an earlier cycle
//   loss                 the frame dropped
//   unacceptable delay   the frame held past the deadline: delivered between cycles or in the next
//   insertion            an extra frame from a foreign node: an unconfigured joint's
//                        identifier, or a configured one sealed with a foreign address
//   masquerade           the frame replaced by one with the right identifier, layout and
//                        counter but other data, sealed by another node
//   addressing           the frame delivered under another joint's (or the other kind's) identifier
//
// Host code for host_sim and the tests (host_sim/can_link/can_sensor_link.hpp).
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <random>
#include <vector>

#include "tauguard/hal/can/can_frame.hpp"
#include "tauguard/hal/inprocess_can/inprocess_bus.hpp"

namespace tauguard::hal::inprocess {

enum class CommError : std::uint8_t {
  kCorruption,
  kRepetition,
  kIncorrectSequence,
  kLoss,
  kDelay,
  kInsertion,
  kMasquerade,
  kAddressing,
};
inline constexpr int kNumCommErrors = 8;
const char* comm_error_name(CommError e);

class FaultyGateway {
 public:
  // `module_addresses`: the real modules' safety addresses (a masquerader is anyone else).
  FaultyGateway(InProcessEndpoint& modules_side, InProcessEndpoint& coprocessor_side,
                std::vector<std::uint16_t> module_addresses, std::uint64_t seed);

  // The next forward_up() applies `e` to one of its frames.
  void arm(CommError e) {
    armed_ = true;
    error_ = e;
  }

  // A control for the tests, not a communication error: corruption of the data bytes with
  // the CRC recomputed under the real module's address, as a module with faulty software
  // would send it. The safety layer cannot see it by design; the campaign's payload check must.
  void set_reseal_corruption(bool on) { reseal_ = on; }

  void forward_down();  // co-processor -> modules, unchanged
  // modules -> co-processor for `cycle`: frames held from the last cycle first, then this
  // cycle's. Returns the cycle in which the armed error reaches the receiver (the one the
  // protocol must detect it in), or -1 if none was armed.
  std::int64_t forward_up(std::uint32_t cycle);
  // Frames delayed to "after the deadline, before the next sync".
  void release_between_cycles();

  std::uint64_t frames_forwarded() const { return forwarded_; }

 private:
  void pass(const can::CanFrame& f);
  std::uint32_t random(std::uint32_t n) { return static_cast<std::uint32_t>(rng_() % n); }
  std::uint16_t foreign_address();

  InProcessEndpoint& modules_;
  InProcessEndpoint& coprocessor_;
  std::vector<std::uint16_t> addresses_;
  std::mt19937_64 rng_;
  bool armed_ = false;
  bool reseal_ = false;
  CommError error_ = CommError::kLoss;
  std::vector<can::CanFrame> between_, next_cycle_;
  std::map<std::uint16_t, std::deque<can::CanFrame>> history_;  // per identifier, newest last
  std::uint64_t forwarded_ = 0;
};

}  // namespace tauguard::hal::inprocess
