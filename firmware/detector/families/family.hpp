// What a threshold family is, in one place: each file of this folder describes one family
// completely, and everything else (the Config, the band evaluation, the calibration file's
// reader and writer, the header emitter, the scene keys, the replay and the scorer) is
// derived from those descriptions through all.hpp. A family file declares a struct with:
//
//   static constexpr Family kId;            // its bit in Output::crossed and its index
//   static constexpr const char* kName;     // in files, scenes and tables: "time_variant"
//   static constexpr const char* kCppName;  // in emitted C++ names: "TimeVariant"
//   static constexpr Residual kResidual;    // the residual its band is compared with
//   static constexpr Stage kStage;          // the stage its band is counted in (stage_probe.hpp)
//   static constexpr ParamInfo kParams[];   // its parameters, in file order
//   parameters(p), configured(c)           // std::tie of the Parameters<N> and the
//                                          // Config<Arith, N> members, in kParams order
//   band(c, in, j, lo, hi, st)             // its band on joint j (the equation)
//
// `in` of band() is the detector's per-cycle state (detector.hpp, BandView): h(j), the lags'
// outputs friction_lag(j), sign_lag(j), fme_lag(j), sfe_lag(j), the velocity bin bin(j) and
// the model-based band model_band(j). Adding a family is its file here, one
// line in all.hpp, a member in Parameters and Config, its fit, its tests and its docs
// (docs/detector.md, "One file per family").
#pragma once

#include <cstdint>

#include "detector/families.hpp"

namespace tauguard::detector {

// The residuals the families watch: r (eq. 4.4, the motor torque), r_s (eq. 4.9, the joint
// torque sensors), tau_c (eq. 3.16, the direct estimate).
enum class Residual : std::uint8_t { kMotor, kSensor, kDirect };

// How a parameter is held: a per-joint number in the signal format (N m: a band edge) or in
// the coefficient format (a gain or ratio), a per-joint choice between two named variants,
// or a per-joint velocity-indexed table (model error, lower and upper edges; eq. 4.35).
enum class ParamKind : std::uint8_t { kSignal, kCoef, kChoice, kTable };

struct ParamInfo {
  const char* name;        // in the calibration file's section of the family ("beta")
  const char* member;      // the Parameters<N> member, which is also the scene key ("constant_beta")
  ParamKind kind;
  const char* unit;        // "" for ratios
  bool non_negative;       // files refuse a value below 0
  const char* choice_false = nullptr;  // kChoice: the variant named by false ...
  const char* choice_true = nullptr;   // ... and by true
};

}  // namespace tauguard::detector
