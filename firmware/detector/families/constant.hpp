// The constant band on the motor-torque residual (thesis eq. 4.6, 5.32): |r_j| > beta_j.
#pragma once

#include <tuple>

#include "detector/families/family.hpp"
#include "detector/stage_probe.hpp"

namespace tauguard::detector::families {

struct Constant {
  static constexpr Family kId = Family::kConstant;
  static constexpr const char* kName = "constant";
  static constexpr const char* kCppName = "Constant";
  static constexpr Residual kResidual = Residual::kMotor;
  static constexpr Stage kStage = Stage::kConstantBands;
  static constexpr ParamInfo kParams[] = {{"beta", "constant_beta", ParamKind::kSignal, "N m", true}};
  template <class P> static constexpr auto parameters(P& p) { return std::tie(p.constant_beta); }
  template <class C> static constexpr auto configured(C& c) { return std::tie(c.constant_beta); }

  template <class A, class Cfg, class In, class S, class St>
  static constexpr void band(const Cfg& c, const In&, int j, S& lo, S& hi, St& st) {
    lo = A::neg(c.constant_beta[j], st);
    hi = c.constant_beta[j];
  }
};

}  // namespace tauguard::detector::families
