// The time-variant band on the motor-torque residual (thesis eq. 5.31, 5.33):
// gamma h + eps_fr lag(tau_fr) - alpha < r < gamma h + eps_fr lag(tau_fr) + alpha; in the
// LWR variant (eq. 5.39) the friction term is -C lag(sgn(qd)) instead.
#pragma once

#include <tuple>

#include "detector/families/family.hpp"
#include "detector/stage_probe.hpp"

namespace tauguard::detector::families {

struct TimeVariant {
  static constexpr Family kId = Family::kTimeVariant;
  static constexpr const char* kName = "time_variant";
  static constexpr const char* kCppName = "TimeVariant";
  static constexpr Residual kResidual = Residual::kMotor;
  static constexpr Stage kStage = Stage::kTimeVariantBand;
  static constexpr ParamInfo kParams[] = {
      {"variant", "tv_lwr_variant", ParamKind::kChoice, "", false, "eps_fr", "lwr"},
      {"alpha", "tv_alpha", ParamKind::kSignal, "N m", true},
      {"gamma", "tv_gamma", ParamKind::kCoef, "", false},
      {"eps_fr", "tv_eps_fr", ParamKind::kCoef, "", false},
      {"C", "tv_lwr_c", ParamKind::kCoef, "N m", false}};
  template <class P> static constexpr auto parameters(P& p) {
    return std::tie(p.tv_lwr_variant, p.tv_alpha, p.tv_gamma, p.tv_eps_fr, p.tv_lwr_c);
  }
  template <class C> static constexpr auto configured(C& c) {
    return std::tie(c.tv_lwr_variant, c.tv_alpha, c.tv_gamma, c.tv_eps_fr, c.tv_lwr_c);
  }

  template <class A, class Cfg, class In, class S, class St>
  static constexpr void band(const Cfg& c, const In& in, int j, S& lo, S& hi, St& st) {
    const S friction = c.tv_lwr_variant[j] ? A::neg(A::scale(in.sign_lag(j), c.tv_lwr_c[j], st), st)
                                           : A::scale(in.friction_lag(j), c.tv_eps_fr[j], st);
    const S centre = A::add(A::scale(in.h(j), c.tv_gamma[j], st), friction, st);
    lo = A::sub(centre, c.tv_alpha[j], st);
    hi = A::add(centre, c.tv_alpha[j], st);
  }
};

}  // namespace tauguard::detector::families
