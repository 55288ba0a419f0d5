// The model-based band on the direct estimate (thesis eq. 3.16, 3.36, 3.39):
// |tau_c,j| > B_c,j(q, qd, qdd) = the generated band (eq. 3.36 without its constant terms)
// + model_band_constant_j (|tau~_L| + |tau~_fr| + B_d). The generated part comes with the
// observer's terms (Model::observer_and_model_terms); the detector adds the constant.
#pragma once

#include <tuple>

#include "detector/families/family.hpp"
#include "detector/stage_probe.hpp"

namespace tauguard::detector::families {

struct ModelBased {
  static constexpr Family kId = Family::kModelBased;
  static constexpr const char* kName = "model_based";
  static constexpr const char* kCppName = "ModelBased";
  static constexpr Residual kResidual = Residual::kDirect;
  static constexpr Stage kStage = Stage::kModelBasedBand;
  static constexpr ParamInfo kParams[] = {{"constant", "model_band_constant", ParamKind::kSignal, "N m", true}};
  template <class P> static constexpr auto parameters(P& p) { return std::tie(p.model_band_constant); }
  template <class C> static constexpr auto configured(C& c) { return std::tie(c.model_band_constant); }

  template <class A, class Cfg, class In, class S, class St>
  static constexpr void band(const Cfg&, const In& in, int j, S& lo, S& hi, St& st) {
    lo = A::neg(in.model_band(j), st);
    hi = in.model_band(j);
  }
};

}  // namespace tauguard::detector::families
