// From the receiver's raw JointSample to the detector's Input, for both arithmetics: the
// fixed-point build takes the position unchanged (Q28 is the detector's Angle) and shifts
// the Q7 torques to Q20; the double twin scales by the same powers of two, so both see
// exactly the transmitted values. Velocity and acceleration are not transmitted: the
// detector differentiates the angles (Parameters::use_module_velocity = false).
#pragma once

#include <cstdint>

#include "tauguard/hal/can/cycle_receiver.hpp"
#include "tauguard/hal/can/protocol.hpp"
#include "tauguard/firmware/detector/arith.hpp"
#include "tauguard/firmware/detector/io.hpp"

namespace tauguard::hal::can {

template <class Arith>
constexpr typename Arith::Angle angle_from_raw(std::int32_t raw) {
  if constexpr (Arith::kIsFixed) {
    static_assert(Arith::kAngleFrac == kPositionFrac, "the position format is the detector's Angle");
    return raw;
  } else {
    return static_cast<double>(raw) / static_cast<double>(std::int64_t{1} << kPositionFrac);
  }
}

template <class Arith>
constexpr typename Arith::Signal torque_from_raw(std::int16_t raw) {
  if constexpr (Arith::kIsFixed) {
    static_assert(Arith::kSignalFrac >= kTorqueFrac, "Q7 torques widen into the Signal format");
    return {static_cast<std::int32_t>(raw) * (std::int32_t{1} << (Arith::kSignalFrac - kTorqueFrac))};
  } else {
    return static_cast<double>(raw) / static_cast<double>(1 << kTorqueFrac);
  }
}

template <class Arith, int N>
void fill_input(const JointSample& sample, std::uint32_t fault, detector::Input<Arith, N>& in) {
  static_assert(N <= kMaxJoints, "the receiver carries at most kMaxJoints joints");
  in.sequence = sample.cycle;
  in.hal_fault = fault;
  for (int j = 0; j < N; ++j) {
    in.q[j] = angle_from_raw<Arith>(sample.q[j]);
    in.tau_s[j] = torque_from_raw<Arith>(sample.tau_s[j]);
    in.tau_m[j] = torque_from_raw<Arith>(sample.tau_m[j]);
  }
}

}  // namespace tauguard::hal::can
