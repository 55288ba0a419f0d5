// The threshold families of the detector, the residual each one watches, and the fault
// codes of the monitors (docs/detector.md lists them with their causes).
#pragma once

#include <cstdint>

namespace tauguard::detector {

// Each family compares one residual with a band [lo, hi] per joint.
enum class Family : std::uint8_t {
  kConstant = 0,        // |r_j| > beta_j on the motor-torque observer (eq. 4.6, 5.32)
  kConstantSensor,      // |r_s,j| > beta_s,j on the joint-torque-sensor observer (eq. 4.9)
  kModelBased,          // |tau_c,j| > B_c,j(t) on the direct estimate (eq. 3.16, 3.36, 3.39)
  kVelocity,            // LT < r < UT (eq. 4.34 to 4.36)
  kVelocitySensor,      // LT_s < r_s < UT_s (eq. 4.37 to 4.39)
  kTimeVariant,         // b_2L < r < b_2H (eq. 5.31, 5.33; LWR variant eq. 5.39)
};
inline constexpr int kNumFamilies = 6;

constexpr std::uint8_t family_bit(Family f) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(f)); }

// How the families' verdicts combine into the collision flag.
enum class Combination : std::uint8_t {
  kAny = 0,     // any enabled family on any joint (eq. 3.37, 3.39, 5.31)
  kNamed,       // only the named family decides; the others are reported
  kKOfN,        // at least k of the enabled families see a crossing (on any joint)
};

// Fault codes: bits of Output::faults. Each asserts the safe output in the cycle it is seen.
enum Fault : std::uint32_t {
  kFaultStaleInput = 1u << 0,              // no fresh sample for more than stale_cycles cycles
  kFaultSequenceJump = 1u << 1,            // sample sequence number not last + 1
  kFaultRawOutOfRange = 1u << 2,           // joint angle or torque outside its plausible range
  kFaultImplausibleVelocity = 1u << 3,     // velocity estimate beyond its limit
  kFaultImplausibleAcceleration = 1u << 4, // acceleration estimate beyond its limit
  kFaultSaturation = 1u << 5,              // a fixed-point store saturated in this cycle
  kFaultHalCheck = 1u << 6,                // the HAL reported a failed check (Input::hal_fault)
};
inline constexpr int kNumFaults = 7;

}  // namespace tauguard::detector
