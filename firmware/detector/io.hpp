// What the detector reads and writes every cycle. The HAL backends (hal/) and host_sim fill
// Input from their joint data; Output goes to the safety output and to logs.
#pragma once

#include <cstdint>

#include "detector/families.hpp"

namespace tauguard::detector {

template <class Arith, int N>
struct Input {
  using S = typename Arith::Signal;
  std::uint32_t sequence = 0;   // incremented by the source for every fresh sample
  typename Arith::Angle q[N] = {};  // joint angles, rad
  S qd[N] = {};    // joint velocities, rad/s (read when Parameters::use_module_velocity)
  S qdd[N] = {};   // joint accelerations, rad/s^2 (read when use_module_acceleration)
  S tau_m[N] = {};  // motor (or commanded link) torque, N m: the tau_m of eq. 4.4
  S tau_s[N] = {};  // joint torque sensors, N m: the tau_s of eq. 4.9 (if fitted)
  std::uint32_t hal_fault = 0;  // non-zero: the HAL saw a failed check (CRC, timeout, ...)
  bool reset = false;           // clears the latched collision and faults (if gone)
};

template <class Arith, int N>
struct Output {
  using S = typename Arith::Signal;
  std::uint32_t cycle = 0;          // cycles stepped since construction
  bool collision = false;           // latched until reset
  bool collision_now = false;       // this cycle's decision
  bool safe_output = false;         // assert the stop: collision || latched fault
  std::uint32_t faults = 0;         // Fault bits seen in this cycle
  std::uint32_t latched_faults = 0; // Fault bits seen since the last effective reset
  std::uint32_t hal_fault = 0;      // the HAL's code, as received
  std::uint8_t crossed[N] = {};     // per joint: family bits whose band is crossed now
  std::uint8_t contact[N] = {};     // per joint: family bits whose contact level is crossed
  std::uint8_t families_crossing = 0;  // family bits crossed on any enabled joint
  std::int8_t candidate_joint = -1;    // most distal crossing joint (0-based) now, -1 none
  bool detected = false;               // a collision has been declared since construction
  std::uint32_t first_detection_cycle = 0;
  std::int8_t first_candidate_joint = -1;
  // Residuals: r (eq. 4.4), r_s (eq. 4.9), the direct estimate tau_c (eq. 3.16), h (5.30).
  S r[N] = {}, r_s[N] = {}, tau_c[N] = {}, h[N] = {};
  // Band edges of every family (valid where enabled).
  S lower[kNumFamilies][N] = {}, upper[kNumFamilies][N] = {};
  // State estimate and friction estimates of this cycle.
  S qd[N] = {}, qdd[N] = {}, tau_fr[N] = {}, tau_fr_link[N] = {};
};

}  // namespace tauguard::detector
