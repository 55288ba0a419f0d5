// The velocity-based band on the torque-sensor residual (thesis eq. 4.37 to 4.39):
// L_s(qd) + gamma_s h - lag(tau_sfe(qd)) < r_s < U_s(qd) + gamma_s h - lag(tau_sfe(qd)).
#pragma once

#include <tuple>

#include "detector/families/family.hpp"
#include "detector/stage_probe.hpp"

namespace tauguard::detector::families {

struct VelocitySensor {
  static constexpr Family kId = Family::kVelocitySensor;
  static constexpr const char* kName = "velocity_sensor";
  static constexpr const char* kCppName = "VelocitySensor";
  static constexpr Residual kResidual = Residual::kSensor;
  static constexpr Stage kStage = Stage::kVelocityBands;
  static constexpr ParamInfo kParams[] = {{"gamma", "velocity_sensor_gamma", ParamKind::kCoef, "", false},
                                          {"table", "velocity_sensor_table", ParamKind::kTable, "N m", false}};
  template <class P> static constexpr auto parameters(P& p) { return std::tie(p.velocity_sensor_gamma, p.velocity_sensor_table); }
  template <class C> static constexpr auto configured(C& c) { return std::tie(c.velocity_sensor_gamma, c.velocity_sensor_table); }

  template <class A, class Cfg, class In, class S, class St>
  static constexpr void band(const Cfg& c, const In& in, int j, S& lo, S& hi, St& st) {
    const auto& t = c.velocity_sensor_table[j];
    const S shift = A::sub(A::scale(in.h(j), c.velocity_sensor_gamma[j], st), in.sfe_lag(j), st);
    lo = A::add(t.lower[in.bin(j)], shift, st);
    hi = A::add(t.upper[in.bin(j)], shift, st);
  }
};

}  // namespace tauguard::detector::families
