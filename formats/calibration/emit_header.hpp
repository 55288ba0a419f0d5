// The C++ header form of a calibration, for the MCU build: a constexpr function that takes
// a Parameters<N> (e.g. the robot's defaults) and returns it with the calibration applied,
// so that the fitted values reach the detector's Config through quantize() at compile time:
//
//   #include "puma560/puma560_detector.hpp"
//   #include "puma560_calibration.hpp"
//   namespace cal = tauguard::calibration::generated::puma560;
//   static_assert(cal::fitted_for(tauguard::detector::robots::puma560::kDefaults));
//   inline constexpr auto kConfig = tauguard::detector::quantize<tauguard::detector::FixedArith>(
//       cal::apply(tauguard::detector::robots::puma560::kDefaults));
#pragma once

#include <string>

#include "tauguard/formats/calibration/calibration.hpp"

namespace tauguard::calibration {

// source: how the header names its origin (the calibration file's path and hash).
std::string calibration_header(const Calibration& c, const std::string& source);

}  // namespace tauguard::calibration
