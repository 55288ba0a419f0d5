#include "tauguard/hal/inprocess_can/fault_injector.hpp"

#include <algorithm>

#include "tauguard/hal/can/protocol.hpp"

namespace tauguard::hal::inprocess {

const char* comm_error_name(CommError e) {
  switch (e) {
    case CommError::kCorruption: return "corruption";
    case CommError::kRepetition: return "unintended repetition";
    case CommError::kIncorrectSequence: return "incorrect sequence";
    case CommError::kLoss: return "loss";
    case CommError::kDelay: return "unacceptable delay";
    case CommError::kInsertion: return "insertion";
    case CommError::kMasquerade: return "masquerade";
    case CommError::kAddressing: return "addressing";
  }
  return "unknown";
}

FaultyGateway::FaultyGateway(InProcessEndpoint& modules_side, InProcessEndpoint& coprocessor_side,
                             std::vector<std::uint16_t> module_addresses, std::uint64_t seed)
    : modules_(modules_side), coprocessor_(coprocessor_side), addresses_(std::move(module_addresses)), rng_(seed) {}

void FaultyGateway::pass(const can::CanFrame& f) {
  ++forwarded_;
  coprocessor_.send(f);
}

std::uint16_t FaultyGateway::foreign_address() {
  for (;;) {
    const auto a = static_cast<std::uint16_t>(rng_());
    if (std::find(addresses_.begin(), addresses_.end(), a) == addresses_.end()) return a;
  }
}

void FaultyGateway::forward_down() {
  can::CanFrame f;
  while (coprocessor_.receive(f)) modules_.send(f);
}

void FaultyGateway::release_between_cycles() {
  for (const can::CanFrame& f : between_) pass(f);
  between_.clear();
}

std::int64_t FaultyGateway::forward_up(std::uint32_t cycle) {
  for (const can::CanFrame& f : next_cycle_) pass(f);
  next_cycle_.clear();

  std::vector<can::CanFrame> frames;
  can::CanFrame f;
  while (modules_.receive(f)) {
    if (f.error == 0) frames.push_back(f);
  }
  const std::vector<can::CanFrame> originals = frames;
  std::int64_t detect = -1;
  if (armed_ && !frames.empty()) {
    armed_ = false;
    detect = cycle;
    const std::size_t target = random(static_cast<std::uint32_t>(frames.size()));
    can::CanFrame& t = frames[target];
    int joint = -1;
    const can::FrameKind kind = can::classify(t.id, joint);
    switch (error_) {
      case CommError::kCorruption: {
        // Bits 0..63 data, 64..74 identifier; 1 to 5 distinct bits (the control: data bytes
        // 0..4 only, then sealed again).
        const int flips = 1 + static_cast<int>(random(5));
        std::vector<int> bits;
        while (static_cast<int>(bits.size()) < flips) {
          const int b = static_cast<int>(random(reseal_ ? 40 : 75));
          if (std::find(bits.begin(), bits.end(), b) == bits.end()) bits.push_back(b);
        }
        for (int b : bits) {
          if (b < 64) {
            t.data[b / 8] = static_cast<std::uint8_t>(t.data[b / 8] ^ (1u << (b % 8)));
          } else {
            t.id = static_cast<std::uint16_t>(t.id ^ (1u << (b - 64)));
          }
        }
        if (reseal_ && joint >= 0 && joint < static_cast<int>(addresses_.size())) {
          can::seal(t, t.data[can::kSequenceByte], addresses_[static_cast<std::size_t>(joint)]);
        }
        break;
      }
      case CommError::kRepetition:
        if (random(2) == 0) {
          frames.insert(frames.begin() + static_cast<std::ptrdiff_t>(target) + 1, t);
        } else {
          next_cycle_.push_back(t);
          detect = cycle + 1;
        }
        break;
      case CommError::kIncorrectSequence: {
        const std::deque<can::CanFrame>& h = history_[t.id];
        if (h.empty()) {  // nothing older yet: swap in a frame from the future instead
          can::CanFrame ahead = t;
          ahead.data[can::kSequenceByte] = static_cast<std::uint8_t>(cycle + 1);
          t = ahead;  // (its CRC no longer matches either)
        } else {
          t = h[random(static_cast<std::uint32_t>(h.size()))];
        }
        break;
      }
      case CommError::kLoss:
        frames.erase(frames.begin() + static_cast<std::ptrdiff_t>(target));
        break;
      case CommError::kDelay:
        (random(2) == 0 ? between_ : next_cycle_).push_back(t);
        frames.erase(frames.begin() + static_cast<std::ptrdiff_t>(target));
        break;
      case CommError::kInsertion: {
        can::CanFrame extra;
        if (random(2) == 0) {
          // An unconfigured joint's identifier inside the co-processor's filter range.
          const int unconfigured = static_cast<int>(addresses_.size()) +
                                   static_cast<int>(random(static_cast<std::uint32_t>(can::kMaxJointIds - addresses_.size())));
          extra = can::encode_position(unconfigured, cycle, {static_cast<std::int32_t>(rng_()), 0}, foreign_address());
        } else {
          extra = can::encode_torque(joint, cycle, {static_cast<std::int16_t>(rng_()), 0, 0}, foreign_address());
        }
        frames.insert(frames.begin() + static_cast<std::ptrdiff_t>(random(static_cast<std::uint32_t>(frames.size() + 1))),
                      extra);
        break;
      }
      case CommError::kMasquerade: {
        const std::int32_t value = static_cast<std::int32_t>(rng_());
        t = kind == can::FrameKind::kPosition
                ? can::encode_position(joint, cycle, {value, 0}, foreign_address())
                : can::encode_torque(joint, cycle, {static_cast<std::int16_t>(value), 0, 0}, foreign_address());
        break;
      }
      case CommError::kAddressing: {
        const int joints = static_cast<int>(addresses_.size());
        if (random(3) == 0) {  // the other kind's identifier of the same joint
          t.id = kind == can::FrameKind::kPosition ? can::torque_id(joint) : can::position_id(joint);
        } else {
          const int other = (joint + 1 + static_cast<int>(random(static_cast<std::uint32_t>(joints - 1)))) % joints;
          t.id = kind == can::FrameKind::kPosition ? can::position_id(other) : can::torque_id(other);
        }
        break;
      }
    }
  }
  for (const can::CanFrame& g : frames) {
    pass(g);
  }
  // This cycle's frames as the modules sent them, for later out-of-sequence replays (at most
  // 255 cycles back: 256 would carry the same 8-bit counter, see docs/can-protocol.md).
  for (const can::CanFrame& g : originals) {
    std::deque<can::CanFrame>& h = history_[g.id];
    h.push_back(g);
    if (h.size() > 255) h.pop_front();
  }
  return detect;
}

}  // namespace tauguard::hal::inprocess
