// The constant band on the torque-sensor residual (thesis eq. 4.9 with eq. 5.32's rule):
// |r_s,j| > beta_s,j.
#pragma once

#include <tuple>

#include "detector/families/family.hpp"
#include "detector/stage_probe.hpp"

namespace tauguard::detector::families {

struct ConstantSensor {
  static constexpr Family kId = Family::kConstantSensor;
  static constexpr const char* kName = "constant_sensor";
  static constexpr const char* kCppName = "ConstantSensor";
  static constexpr Residual kResidual = Residual::kSensor;
  static constexpr Stage kStage = Stage::kConstantBands;
  static constexpr ParamInfo kParams[] = {{"beta", "constant_sensor_beta", ParamKind::kSignal, "N m", true}};
  template <class P> static constexpr auto parameters(P& p) { return std::tie(p.constant_sensor_beta); }
  template <class C> static constexpr auto configured(C& c) { return std::tie(c.constant_sensor_beta); }

  template <class A, class Cfg, class In, class S, class St>
  static constexpr void band(const Cfg& c, const In&, int j, S& lo, S& hi, St& st) {
    lo = A::neg(c.constant_sensor_beta[j], st);
    hi = c.constant_sensor_beta[j];
  }
};

}  // namespace tauguard::detector::families
