#include "tauguard/hal/can/joint_module_emulator.hpp"

#include <cmath>
#include <limits>

namespace tauguard::hal::can {
namespace {

template <class Int>
Int round_saturate(double v) {
  if (std::isnan(v)) return 0;
  const double r = std::nearbyint(v);
  if (r >= static_cast<double>(std::numeric_limits<Int>::max())) return std::numeric_limits<Int>::max();
  if (r <= static_cast<double>(std::numeric_limits<Int>::min())) return std::numeric_limits<Int>::min();
  return static_cast<Int>(r);
}

}  // namespace

std::int32_t position_to_raw(double rad) { return round_saturate<std::int32_t>(std::ldexp(rad, kPositionFrac)); }
std::int16_t torque_to_raw(double newton_metre) {
  return round_saturate<std::int16_t>(std::ldexp(newton_metre, kTorqueFrac));
}

int JointModuleEmulator::on_frame(const CanFrame& frame, CanFrame reply[2]) {
  if (frame.error != 0) return 0;
  if (frame.id != kIdSync && frame.id != kIdStop) return 0;  // other modules' frames
  if (!crc_matches(frame, coprocessor_)) {
    ++rejected_;
    return 0;
  }
  if (frame.id == kIdStop) {
    // Only a stop of the cycle whose sync the module last accepted: an old or replayed stop
    // frame (one that says "released" in particular) is refused.
    if (!sync_valid_ || sequence_of(frame) != static_cast<std::uint8_t>(sync_cycle_)) {
      ++rejected_;
      return 0;
    }
    last_stop_ = decode_stop(frame);
    stop_ = (last_stop_.flags & kStopAsserted) != 0;
    if (!stop_) self_stopped_ = false;  // the co-processor released the stop
    last_valid_us_ = frame.timestamp_us;
    return 0;
  }
  const std::uint32_t cycle = decode_sync(frame);
  if (sequence_of(frame) != static_cast<std::uint8_t>(cycle)) {
    ++rejected_;
    return 0;
  }
  last_valid_us_ = frame.timestamp_us;
  sync_cycle_ = cycle;
  sync_valid_ = true;
  reply[0] = encode_position(joint_, cycle, {position_to_raw(m_.q), m_.status}, own_);
  reply[1] = encode_torque(joint_, cycle, {torque_to_raw(m_.tau_s), torque_to_raw(m_.tau_m), m_.status}, own_);
  return 2;
}

}  // namespace tauguard::hal::can
