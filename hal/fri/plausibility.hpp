// The plausible ranges of a measurement datagram's fields. A value outside them is not
// something the LWR can produce (a corrupted datagram, a wrong robot, a sender that is not
// a KRC), so the datagram is rejected before its data reaches the detector.
#pragma once

#include "tauguard/hal/fri/fri_layout.hpp"

namespace tauguard::fri {

struct PlausibleRanges {
  float position_min[kJoints] = {};  // rad, msrJntPos and cmdJntPos + offset
  float position_max[kJoints] = {};
  float torque_max[kJoints] = {};    // N m, |msrJntTrq| and |gravity|
  float external_torque_max[kJoints] = {};  // N m, |estExtJntTrq|
  float mass_max = 0;                // kg m^2, |massMatrix element|; the diagonal must be > 0
  float reach_m = 0;                 // m, |frame position| components
  float rotation_max = 0;            // |rotation element| (1 plus rounding)
  float sample_time_min = 0;         // s, desiredMsr/CmdSampleTime
  float sample_time_max = 0;
};

// The KUKA LWR IV+ (robots/lwr4.yaml, through the generated headers): the detector's own
// monitor limits (robots/lwr4_detector.yaml: the joint limits plus 2 degrees, 1.5 times
// the torque limits), 2 times the
// torque limits for KUKA's external torque estimate, mass matrix elements up to 50 kg m^2
// (the LWR's largest, joint 1 stretched, is about 5), a reach of 1.5 m (the arm is 1.18 m
// long fully stretched), and sample times 1 ms to 100 ms with 5 % tolerance.
PlausibleRanges lwr4_plausible_ranges();

}  // namespace tauguard::fri
