// How the detector calls a robot's generated model (firmware/generated/<robot>/): one
// binding per robot and arithmetic, so that the detector template stays robot-independent.
//
// A binding Model<Arith> provides
//   kDof
//   observer_terms(q, qd, p, ctqd, g, st)      p = M qd, C(q,qd)' qd, g(q)
//   inverse_dynamics(q, qd, qdd, tau, st)      M qdd + C qd + g (the eq. 3.16 estimate)
//   model_band(q, qd, qdd, band, st)           the generated part of B_c (eq. 3.36)
// The fixed-point bindings convert the detector's Q20 signals to the generated functions'
// input formats (kQdFrac, kQddFrac) and their per-output formats back to Q20, each with
// rounding and saturation into st.
#pragma once

#include <cstdint>

#include "detector/arith.hpp"

namespace tauguard::detector::binding_detail {

template <int N>
constexpr void to_formats(const FixedArith::Signal (&in)[N], const std::int8_t (&frac)[N], std::int32_t (&out)[N],
                          fx::Status& st) {
  for (int i = 0; i < N; ++i) out[i] = fx::rescale_dyn(in[i].raw, FixedArith::kSignalFrac, frac[i], st);
}

template <int N, int M>
constexpr void from_formats(const std::int32_t (&in)[M], const std::int8_t (&frac)[M], int offset,
                            FixedArith::Signal (&out)[N], fx::Status& st) {
  for (int i = 0; i < N; ++i) out[i].raw = fx::rescale_dyn(in[offset + i], frac[offset + i], FixedArith::kSignalFrac, st);
}

}  // namespace tauguard::detector::binding_detail

// Defines tauguard::detector::models::<robot><Arith> for a robot whose generated files are
// <robot>/<robot>_model.hpp and <robot>/<robot>_model_fx.hpp. Used once per robot in
// firmware/detector/models/<robot>.hpp.
#define TAUGUARD_DETECTOR_MODEL_BINDING(robot)                                                                  \
  namespace tauguard::detector::models::robot {                                                                \
  namespace gen = ::tauguard::generated::robot;                                                                \
  template <class Arith>                                                                                        \
  struct Model;                                                                                                 \
  template <>                                                                                                   \
  struct Model<DoubleArith> {                                                                                   \
    static constexpr int kDof = gen::kDof;                                                                      \
    using V = double[kDof];                                                                                     \
    static void observer_terms(const V& q, const V& qd, V& p, V& ctqd, V& g, fx::Status&) {                    \
      double out[3 * kDof];                                                                                     \
      gen::observer_terms(q, qd, out);                                                                          \
      for (int i = 0; i < kDof; ++i) {                                                                          \
        p[i] = out[i];                                                                                          \
        ctqd[i] = out[kDof + i];                                                                                \
        g[i] = out[2 * kDof + i];                                                                               \
      }                                                                                                         \
    }                                                                                                           \
    static void inverse_dynamics(const V& q, const V& qd, const V& qdd, V& tau, fx::Status&) {                 \
      gen::inverse_dynamics(q, qd, qdd, tau);                                                                   \
    }                                                                                                           \
    static void model_band(const V& q, const V& qd, const V& qdd, V& band, fx::Status&) {                      \
      gen::model_band(q, qd, qdd, band);                                                                        \
    }                                                                                                           \
  };                                                                                                            \
  template <>                                                                                                   \
  struct Model<FixedArith> {                                                                                    \
    static constexpr int kDof = gen::kDof;                                                                      \
    using S = FixedArith::Signal;                                                                               \
    using A = std::int32_t[kDof];                                                                               \
    using V = S[kDof];                                                                                          \
    static void observer_terms(const A& q, const V& qd, V& p, V& ctqd, V& g, fx::Status& st) {                 \
      std::int32_t qd_in[kDof], out[3 * kDof];                                                                  \
      binding_detail::to_formats(qd, gen::kQdFrac, qd_in, st);                                                  \
      gen::observer_terms_fx(q, qd_in, out, st);                                                                \
      binding_detail::from_formats(out, gen::k_observer_terms_frac, 0, p, st);                                  \
      binding_detail::from_formats(out, gen::k_observer_terms_frac, kDof, ctqd, st);                            \
      binding_detail::from_formats(out, gen::k_observer_terms_frac, 2 * kDof, g, st);                           \
    }                                                                                                           \
    static void inverse_dynamics(const A& q, const V& qd, const V& qdd, V& tau, fx::Status& st) {              \
      std::int32_t qd_in[kDof], qdd_in[kDof], out[kDof];                                                        \
      binding_detail::to_formats(qd, gen::kQdFrac, qd_in, st);                                                  \
      binding_detail::to_formats(qdd, gen::kQddFrac, qdd_in, st);                                               \
      gen::inverse_dynamics_fx(q, qd_in, qdd_in, out, st);                                                      \
      binding_detail::from_formats(out, gen::k_inverse_dynamics_frac, 0, tau, st);                              \
    }                                                                                                           \
    static void model_band(const A& q, const V& qd, const V& qdd, V& band, fx::Status& st) {                   \
      std::int32_t qd_in[kDof], qdd_in[kDof], out[kDof];                                                        \
      binding_detail::to_formats(qd, gen::kQdFrac, qd_in, st);                                                  \
      binding_detail::to_formats(qdd, gen::kQddFrac, qdd_in, st);                                               \
      gen::model_band_fx(q, qd_in, qdd_in, out, st);                                                            \
      binding_detail::from_formats(out, gen::k_model_band_frac, 0, band, st);                                   \
    }                                                                                                           \
  };                                                                                                            \
  }
