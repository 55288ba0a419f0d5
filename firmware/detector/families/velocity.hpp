// The velocity-based band on the motor-torque residual (thesis eq. 4.34 to 4.36):
// L(qd) + gamma h + lag(tau_fme(qd)) < r < U(qd) + gamma h + lag(tau_fme(qd)), with the
// tables indexed by the velocity estimate's bin (Parameters::velocity_bin_width).
#pragma once

#include <tuple>

#include "detector/families/family.hpp"
#include "detector/stage_probe.hpp"

namespace tauguard::detector::families {

struct Velocity {
  static constexpr Family kId = Family::kVelocity;
  static constexpr const char* kName = "velocity";
  static constexpr const char* kCppName = "Velocity";
  static constexpr Residual kResidual = Residual::kMotor;
  static constexpr Stage kStage = Stage::kVelocityBands;
  static constexpr ParamInfo kParams[] = {{"gamma", "velocity_gamma", ParamKind::kCoef, "", false},
                                          {"table", "velocity_table", ParamKind::kTable, "N m", false}};
  template <class P> static constexpr auto parameters(P& p) { return std::tie(p.velocity_gamma, p.velocity_table); }
  template <class C> static constexpr auto configured(C& c) { return std::tie(c.velocity_gamma, c.velocity_table); }

  template <class A, class Cfg, class In, class S, class St>
  static constexpr void band(const Cfg& c, const In& in, int j, S& lo, S& hi, St& st) {
    const auto& t = c.velocity_table[j];
    const S shift = A::add(A::scale(in.h(j), c.velocity_gamma[j], st), in.fme_lag(j), st);
    lo = A::add(t.lower[in.bin(j)], shift, st);
    hi = A::add(t.upper[in.bin(j)], shift, st);
  }
};

}  // namespace tauguard::detector::families
