// How the detector calls a robot's generated model (<build>/generated/robots/<robot>/): one
// binding per robot and arithmetic, so that the detector template stays robot-independent.
//
// A binding Model<Arith> provides
//   kDof
//   observer_terms(q, qd, p, ctqd, g, st)      p = M qd, C(q,qd)' qd, g(q)
//   inverse_dynamics(q, qd, qdd, tau, st)      M qdd + C qd + g (the eq. 3.16 estimate)
//   model_band(q, qd, qdd, band, st)           the generated part of B_c (eq. 3.36)
//   observer_and_model_terms(q, qd, qdd, p, ctqd, g, tau, band, st)
//                                              all five in one generated pass (shared sines,
//                                              rotations and products), bit for bit the same
//                                              values: what the detector calls with the
//                                              model-based family
//   payload_observer_regressor(q, qd, y, st)   a flange payload's [Y_p; Y_C'; Y_g], n x 10 each
//   payload_regressor(q, qd, qdd, y, st)       its Y_tau, n x 10: the columns of the last link's
//                                              XX..M, which the detector multiplies by the
//                                              run's payload (Parameters::payload)
// The fixed-point bindings convert the detector's Q20 signals to the generated functions'
// input formats (kQdFrac, kQddFrac) and their per-output formats back to Q20, each with
// rounding and saturation into st.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>

#include "detector/arith.hpp"

namespace tauguard::detector::binding_detail {

// The formats are the generated header's constants (Frac names one of its k..._frac
// arrays), so each conversion is unrolled with constant formats: a shift by an immediate,
// not by a value loaded from the table.
template <const auto& Frac, std::size_t... I>
constexpr void to_formats(const FixedArith::Signal* in, std::int32_t* out, fx::Status& st, std::index_sequence<I...>) {
  ((out[I] = fx::rescale<Frac[I], FixedArith::kSignalFrac>(in[I].raw, st)), ...);
}
template <const auto& Frac, int N>
constexpr void to_formats(const FixedArith::Signal (&in)[N], std::int32_t (&out)[N], fx::Status& st) {
  to_formats<Frac>(in, out, st, std::make_index_sequence<N>{});
}

template <const auto& Frac, int Offset, std::size_t... I>
constexpr void from_formats(const std::int32_t* in, FixedArith::Signal* out, fx::Status& st, std::index_sequence<I...>) {
  ((out[I].raw = fx::rescale<FixedArith::kSignalFrac, Frac[Offset + I]>(in[Offset + I], st)), ...);
}
template <const auto& Frac, int Offset, int N, int M>
constexpr void from_formats(const std::int32_t (&in)[M], FixedArith::Signal (&out)[N], fx::Status& st) {
  static_assert(Offset + N <= M, "from_formats: outputs beyond the generated array");
  from_formats<Frac, Offset>(in, out, st, std::make_index_sequence<N>{});
}

}  // namespace tauguard::detector::binding_detail

// Defines tauguard::detector::models::<robot><Arith> for a robot whose generated files are
// <robot>/<robot>_model.hpp and <robot>/<robot>_model_fx.hpp. Used once per robot in
// <robot>/<robot>_detector.hpp (generated, docs/detector-file.md).
#define TAUGUARD_DETECTOR_MODEL_BINDING(robot)                                                                  \
  namespace tauguard::detector::models::robot {                                                                 \
  namespace gen = ::tauguard::generated::robot;                                                                 \
  template <class Arith>                                                                                        \
  struct Model;                                                                                                 \
  template <>                                                                                                   \
  struct Model<DoubleArith> {                                                                                   \
    static constexpr int kDof = gen::kDof;                                                                      \
    using V = double[kDof];                                                                                     \
    static void observer_terms(const V& q, const V& qd, V& p, V& ctqd, V& g, fx::Status&) {                     \
      double out[3 * kDof];                                                                                     \
      gen::observer_terms(q, qd, out);                                                                          \
      for (int i = 0; i < kDof; ++i) {                                                                          \
        p[i] = out[i];                                                                                          \
        ctqd[i] = out[kDof + i];                                                                                \
        g[i] = out[2 * kDof + i];                                                                               \
      }                                                                                                         \
    }                                                                                                           \
    static void inverse_dynamics(const V& q, const V& qd, const V& qdd, V& tau, fx::Status&) {                  \
      gen::inverse_dynamics(q, qd, qdd, tau);                                                                   \
    }                                                                                                           \
    static void model_band(const V& q, const V& qd, const V& qdd, V& band, fx::Status&) {                       \
      gen::model_band(q, qd, qdd, band);                                                                        \
    }                                                                                                           \
    static void observer_and_model_terms(const V& q, const V& qd, const V& qdd, V& p, V& ctqd, V& g, V& tau,    \
                                         V& band, fx::Status&) {                                                \
      double out[5 * kDof];                                                                                     \
      gen::observer_and_model_terms(q, qd, qdd, out);                                                           \
      for (int i = 0; i < kDof; ++i) {                                                                          \
        p[i] = out[i];                                                                                          \
        ctqd[i] = out[kDof + i];                                                                                \
        g[i] = out[2 * kDof + i];                                                                               \
        tau[i] = out[3 * kDof + i];                                                                             \
        band[i] = out[4 * kDof + i];                                                                            \
      }                                                                                                         \
    }                                                                                                           \
    static constexpr int kPayloadOutputs = 10 * kDof;                                                          \
    static void payload_observer_regressor(const V& q, const V& qd, double (&y)[3 * kPayloadOutputs],          \
                                           fx::Status&) {                                                      \
      gen::payload_observer_regressor(q, qd, y);                                                                \
    }                                                                                                           \
    static void payload_regressor(const V& q, const V& qd, const V& qdd, double (&y)[kPayloadOutputs],         \
                                  fx::Status&) {                                                                \
      gen::payload_regressor(q, qd, qdd, y);                                                                    \
    }                                                                                                           \
  };                                                                                                            \
  template <>                                                                                                   \
  struct Model<FixedArith> {                                                                                    \
    static constexpr int kDof = gen::kDof;                                                                      \
    using S = FixedArith::Signal;                                                                               \
    using A = std::int32_t[kDof];                                                                               \
    using V = S[kDof];                                                                                          \
    static void observer_terms(const A& q, const V& qd, V& p, V& ctqd, V& g, fx::Status& st) {                  \
      std::int32_t qd_in[kDof], out[3 * kDof];                                                                  \
      binding_detail::to_formats<gen::kQdFrac>(qd, qd_in, st);                                                  \
      gen::observer_terms_fx(q, qd_in, out, st);                                                                \
      binding_detail::from_formats<gen::k_observer_terms_frac, 0>(out, p, st);                                  \
      binding_detail::from_formats<gen::k_observer_terms_frac, kDof>(out, ctqd, st);                            \
      binding_detail::from_formats<gen::k_observer_terms_frac, 2 * kDof>(out, g, st);                           \
    }                                                                                                           \
    static void inverse_dynamics(const A& q, const V& qd, const V& qdd, V& tau, fx::Status& st) {               \
      std::int32_t qd_in[kDof], qdd_in[kDof], out[kDof];                                                        \
      binding_detail::to_formats<gen::kQdFrac>(qd, qd_in, st);                                                  \
      binding_detail::to_formats<gen::kQddFrac>(qdd, qdd_in, st);                                               \
      gen::inverse_dynamics_fx(q, qd_in, qdd_in, out, st);                                                      \
      binding_detail::from_formats<gen::k_inverse_dynamics_frac, 0>(out, tau, st);                              \
    }                                                                                                           \
    static void model_band(const A& q, const V& qd, const V& qdd, V& band, fx::Status& st) {                    \
      std::int32_t qd_in[kDof], qdd_in[kDof], out[kDof];                                                        \
      binding_detail::to_formats<gen::kQdFrac>(qd, qd_in, st);                                                  \
      binding_detail::to_formats<gen::kQddFrac>(qdd, qdd_in, st);                                               \
      gen::model_band_fx(q, qd_in, qdd_in, out, st);                                                            \
      binding_detail::from_formats<gen::k_model_band_frac, 0>(out, band, st);                                   \
    }                                                                                                           \
    static void observer_and_model_terms(const A& q, const V& qd, const V& qdd, V& p, V& ctqd, V& g, V& tau,    \
                                         V& band, fx::Status& st) {                                             \
      std::int32_t qd_in[kDof], qdd_in[kDof], out[5 * kDof];                                                    \
      binding_detail::to_formats<gen::kQdFrac>(qd, qd_in, st);                                                  \
      binding_detail::to_formats<gen::kQddFrac>(qdd, qdd_in, st);                                               \
      gen::observer_and_model_terms_fx(q, qd_in, qdd_in, out, st);                                              \
      binding_detail::from_formats<gen::k_observer_and_model_terms_frac, 0>(out, p, st);                        \
      binding_detail::from_formats<gen::k_observer_and_model_terms_frac, kDof>(out, ctqd, st);                  \
      binding_detail::from_formats<gen::k_observer_and_model_terms_frac, 2 * kDof>(out, g, st);                 \
      binding_detail::from_formats<gen::k_observer_and_model_terms_frac, 3 * kDof>(out, tau, st);               \
      binding_detail::from_formats<gen::k_observer_and_model_terms_frac, 4 * kDof>(out, band, st);              \
    }                                                                                                           \
    static constexpr int kPayloadOutputs = 10 * kDof;                                                          \
    static void payload_observer_regressor(const A& q, const V& qd, S (&y)[3 * kPayloadOutputs],               \
                                           fx::Status& st) {                                                   \
      std::int32_t qd_in[kDof], out[3 * kPayloadOutputs];                                                       \
      binding_detail::to_formats<gen::kQdFrac>(qd, qd_in, st);                                                  \
      gen::payload_observer_regressor_fx(q, qd_in, out, st);                                                    \
      binding_detail::from_formats<gen::k_payload_observer_regressor_frac, 0>(out, y, st);                      \
    }                                                                                                           \
    static void payload_regressor(const A& q, const V& qd, const V& qdd, S (&y)[kPayloadOutputs],              \
                                  fx::Status& st) {                                                             \
      std::int32_t qd_in[kDof], qdd_in[kDof], out[kPayloadOutputs];                                             \
      binding_detail::to_formats<gen::kQdFrac>(qd, qd_in, st);                                                  \
      binding_detail::to_formats<gen::kQddFrac>(qdd, qdd_in, st);                                               \
      gen::payload_regressor_fx(q, qd_in, qdd_in, out, st);                                                     \
      binding_detail::from_formats<gen::k_payload_regressor_frac, 0>(out, y, st);                               \
    }                                                                                                           \
  };                                                                                                            \
  }
