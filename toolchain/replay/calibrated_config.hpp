// The calibrated image's configuration (tauguard-replay-calibrated; docs/mcu.md,
// "Calibration in flash"): the LWR's documented defaults with the shipped calibration
// robots/calibrations/lwr4.yaml applied through its generated header
// (firmware/generated/calibrations/lwr4_calibration.hpp) and the five families it fits
// enabled on every joint, quantised by the compiler. It is a constant: the linker places it
// in flash, and no floating point of the derivation reaches the image.
//
// host_sim/scenes/mcu-calibrated-lwr.yaml configures the host's detector the same way; the
// image refuses a recording whose Config differs from this one by a byte, so the two
// cannot drift apart unnoticed.
#pragma once

#include "tauguard/firmware/generated/calibrations/lwr4_calibration.hpp"
#include "tauguard/firmware/detector/config.hpp"
#include "lwr4/lwr4_detector.hpp"
#include "tauguard/toolchain/replay/image_robot.hpp"

namespace tauguard::replay {

static_assert(kJoints == detector::robots::lwr4::kDof, "the calibrated image is the LWR's (toolchain/mcu builds it for lwr4 only)");

constexpr detector::Parameters<kJoints> calibrated_parameters() {
  namespace cal = ::tauguard::calibration::generated::lwr4;
  detector::Parameters<kJoints> p = cal::apply(detector::robots::lwr4::kDefaults);
  using detector::Family;
  for (auto& row : p.enabled) {
    for (bool& e : row) e = false;
  }
  for (const Family f :
       {Family::kConstant, Family::kConstantSensor, Family::kTimeVariant, Family::kVelocity, Family::kVelocitySensor}) {
    for (int j = 0; j < kJoints; ++j) p.enabled[static_cast<int>(f)][j] = true;
  }
  return p;
}

static_assert(calibration::generated::lwr4::fitted_for(calibrated_parameters()),
              "the calibration was fitted at another sample time or K_I than the defaults'");

inline constexpr ConfigT kCalibratedConfig = detector::quantize<Arith>(calibrated_parameters());

}  // namespace tauguard::replay
