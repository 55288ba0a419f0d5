// GENERATED FILE - DO NOT EDIT.
// Generator: tauguard-gen 1 (codegen/), fixed-point emission
// Input: robots/lwr4_zero_pattern.yaml (FNV-1a 64: e279f1242df902f9)
// Model band: robots/lwr4_zero_pattern_model_band.yaml (FNV-1a 64: 32c680700b1fa9b3)
// Regenerate: tauguard-gen --robot robots/lwr4_zero_pattern.yaml --model-band robots/lwr4_zero_pattern_model_band.yaml --out firmware/generated (all robots: cmake --build --preset release --target regenerate)
//
// Integer-only model functions of robot 'lwr4_zero_pattern': int32 values in the Q formats below, int64
// products, every store truncated (floor; firmware/fixed/q_format.hpp). Inputs outside their declared
// ranges are clamped and raise st.saturated; no value computed from clamped inputs can
// leave its format (the plan's proof), so the operations after them do not saturate.
#pragma once

#include <cstdint>

#include "fixed/q_format.hpp"

namespace tauguard::generated::lwr4_zero_pattern {

// Input formats: joint angles in Q28 rad; qd[i] in Q(kQdFrac[i]) rad/s; qdd[i] in Q(kQddFrac[i]) rad/s^2.
inline constexpr int kAngleFrac = 28;
inline constexpr std::int8_t kQdFrac[7] = {29, 29, 28, 28, 28, 28, 28};
inline constexpr std::int8_t kQddFrac[7] = {26, 26, 26, 26, 26, 26, 26};

// generalized momentum p = M(q) qd.
// Operations: 119 add, 159 mul, 0 neg, 0 rescale, 6 sincos; int64 products.
// Proven: outputs within +-37.24340493019393, |error| <= 1.2272325885916746e-05 on every output (per output: lwr4_zero_pattern_model_fx_report.json).
inline constexpr std::int8_t k_momentum_frac[7] = {
    24, 24, 26, 26, 31, 33, 37,
};
void momentum_fx(const std::int32_t (&q_q28)[7], const std::int32_t (&qd)[7], std::int32_t (&out)[7], fx::Status& st);

// C(q, qd)' qd (Christoffel C), the observer's term.
// Operations: 163 add, 194 mul, 0 neg, 0 rescale, 6 sincos; int64 products.
// Proven: outputs within +-224.76957559371888, |error| <= 4.617384947749781e-05 on every output (per output: lwr4_zero_pattern_model_fx_report.json).
inline constexpr std::int8_t k_coriolis_transpose_qd_frac[7] = {
    0, 22, 22, 22, 22, 24, 26,
};
void coriolis_transpose_qd_fx(const std::int32_t (&q_q28)[7], const std::int32_t (&qd)[7], std::int32_t (&out)[7], fx::Status& st);

// gravity torques g(q).
// Operations: 62 add, 98 mul, 1 neg, 0 rescale, 6 sincos; int64 products.
// Proven: outputs within +-169.53076167434298, |error| <= 5.193320600922313e-05 on every output (per output: lwr4_zero_pattern_model_fx_report.json).
inline constexpr std::int8_t k_gravity_frac[7] = {
    22, 22, 24, 24, 29, 31, 0,
};
void gravity_fx(const std::int32_t (&q_q28)[7], std::int32_t (&out)[7], fx::Status& st);

// [p; C(q, qd)' qd; g(q)] in one pass, for the momentum observer.
// Operations: 312 add, 360 mul, 1 neg, 0 rescale, 6 sincos; int64 products.
// Proven: outputs within +-224.76957559371888, |error| <= 5.193320600922313e-05 on every output (per output: lwr4_zero_pattern_model_fx_report.json).
inline constexpr std::int8_t k_observer_terms_frac[21] = {
    24, 24, 26, 26, 31, 33, 37, 0, 22, 22, 22, 22, 24, 26, 22, 22,
    24, 24, 29, 31, 0,
};
void observer_terms_fx(const std::int32_t (&q_q28)[7], const std::int32_t (&qd)[7], std::int32_t (&out)[21], fx::Status& st);

// joint-space inertia M(q), row-major.
// Operations: 397 add, 602 mul, 9 neg, 0 rescale, 6 sincos; int64 products.
// Proven: outputs within +-12.546083546045432, |error| <= 3.891114461580945e-06 on every output (per output: lwr4_zero_pattern_model_fx_report.json).
inline constexpr std::int8_t k_mass_matrix_frac[49] = {
    26, 26, 28, 28, 33, 35, 42, 26, 26, 28, 28, 33, 35, 43, 28, 28,
    30, 30, 35, 36, 43, 28, 28, 30, 30, 35, 36, 43, 33, 33, 34, 35,
    36, 40, 41, 34, 34, 36, 36, 40, 38, 0, 39, 39, 39, 43, 41, 0,
    43,
};
void mass_matrix_fx(const std::int32_t (&q_q28)[7], std::int32_t (&out)[49], fx::Status& st);

// tau = M(q) qdd + C(q, qd) qd + g(q), rigid body and rotors.
// Operations: 241 add, 325 mul, 0 neg, 0 rescale, 6 sincos; int64 products.
// Proven: outputs within +-871.1625955586094, |error| <= 0.00038168912378398046 on every output (per output: lwr4_zero_pattern_model_fx_report.json).
inline constexpr std::int8_t k_inverse_dynamics_frac[7] = {
    20, 20, 21, 21, 26, 28, 32,
};
void inverse_dynamics_fx(const std::int32_t (&q_q28)[7], const std::int32_t (&qd)[7], const std::int32_t (&qdd)[7], std::int32_t (&out)[7], fx::Status& st);

// base regressor Y_b(q, qd, qdd), row-major n x nb: tau = Y_b theta_b.
// Operations: 272 add, 454 mul, 33 neg, 0 rescale, 6 sincos; int64 products.
// Proven: outputs within +-1544.8327139677515, |error| <= 0.0015230712939960011 on every output (per output: lwr4_zero_pattern_model_fx_report.json).
inline constexpr std::int8_t k_base_regressor_frac[175] = {
    26, 26, 26, 27, 0, 25, 24, 25, 24, 23, 23, 24, 23, 22, 21, 22,
    21, 21, 20, 21, 20, 20, 19, 20, 19, 0, 28, 25, 26, 26, 25, 24,
    26, 25, 24, 23, 24, 23, 22, 22, 22, 21, 21, 20, 21, 20, 20, 19,
    20, 19, 0, 0, 0, 0, 0, 24, 24, 25, 25, 24, 24, 24, 23, 23,
    22, 23, 22, 21, 21, 22, 21, 20, 20, 20, 20, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 22, 23, 24, 25, 23, 23, 23, 22, 22, 21, 22, 21,
    21, 20, 21, 20, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 24, 22, 24, 23, 22, 22, 22, 21, 21, 20, 21, 22, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 23, 22,
    23, 23, 21, 21, 21, 23, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 20, 21, 22, 22,
};
void base_regressor_fx(const std::int32_t (&q_q28)[7], const std::int32_t (&qd)[7], const std::int32_t (&qdd)[7], std::int32_t (&out)[175], fx::Status& st);

// Y_C'(q, qd), row-major n x nb: C(q, qd)' qd = Y_C' theta_b.
// Operations: 266 add, 592 mul, 11 neg, 0 rescale, 6 sincos; int64 products.
// Proven: outputs within +-321.63637797753955, |error| <= 6.158966661745551e-05 on every output (per output: lwr4_zero_pattern_model_fx_report.json).
inline constexpr std::int8_t k_coriolis_transpose_regressor_frac[175] = {
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 26, 28, 0, 0, 25, 26,
    27, 28, 26, 25, 24, 26, 25, 24, 25, 25, 24, 24, 24, 24, 23, 23,
    24, 23, 0, 0, 0, 0, 0, 27, 26, 0, 27, 26, 25, 26, 25, 24,
    24, 25, 24, 23, 23, 24, 23, 22, 22, 23, 22, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 25, 25, 0, 26, 24, 23, 24, 24, 23, 23, 24, 23,
    22, 22, 22, 22, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 24, 24, 0, 24, 23, 22, 23, 22, 22, 22, 23, 22, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 23, 23,
    0, 23, 22, 21, 22, 22, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 22, 22, 0, 22,
};
void coriolis_transpose_regressor_fx(const std::int32_t (&q_q28)[7], const std::int32_t (&qd)[7], std::int32_t (&out)[175], fx::Status& st);

// nonzero entries of the Y_k(q) of eq. 3.12, positions in kPieceEntries.
// Operations: 3559 add, 6790 mul, 614 neg, 0 rescale, 6 sincos; int64 products.
// Proven: outputs within +-133.0434206782431, |error| <= 0.0001284965502353876 on every output (per output: lwr4_zero_pattern_model_fx_report.json).
inline constexpr std::int8_t k_regressor_pieces_frac[1978] = {
    29, 28, 29, 29, 28, 30, 28, 28, 29, 29, 28, 27, 28, 28, 27, 27,
    28, 26, 26, 26, 27, 26, 30, 29, 29, 31, 28, 28, 26, 29, 28, 28,
    28, 28, 27, 27, 28, 27, 26, 26, 27, 26, 29, 30, 31, 28, 26, 29,
    28, 28, 26, 29, 27, 27, 28, 28, 27, 27, 27, 27, 28, 29, 29, 26,
    26, 30, 28, 28, 28, 28, 27, 27, 28, 27, 28, 28, 29, 26, 26, 27,
    28, 27, 26, 28, 28, 28, 29, 28, 28, 29, 28, 28, 28, 30, 29, 29,
    31, 29, 29, 26, 29, 28, 28, 29, 28, 27, 27, 28, 27, 26, 26, 27,
    26, 29, 28, 29, 29, 28, 29, 28, 28, 29, 28, 28, 27, 28, 27, 27,
    27, 28, 26, 29, 29, 26, 28, 31, 28, 28, 29, 29, 28, 28, 28, 28,
    27, 27, 28, 27, 28, 29, 31, 28, 29, 30, 28, 28, 26, 28, 27, 27,
    28, 27, 28, 29, 29, 28, 26, 29, 28, 28, 26, 28, 28, 28, 29, 26,
    28, 27, 28, 28, 29, 29, 30, 31, 29, 26, 29, 29, 28, 29, 29, 27,
    27, 29, 28, 27, 27, 27, 27, 29, 29, 26, 28, 31, 29, 29, 29, 29,
    28, 28, 29, 28, 27, 27, 28, 27, 29, 28, 29, 29, 28, 30, 28, 28,
    29, 29, 28, 27, 28, 28, 29, 29, 28, 31, 28, 28, 26, 29, 28, 28,
    28, 28, 28, 30, 31, 26, 29, 31, 28, 28, 26, 30, 28, 29, 31, 28,
    28, 31, 28, 28, 30, 29, 29, 29, 29, 29, 30, 28, 28, 29, 28, 27,
    27, 28, 27, 28, 29, 31, 29, 29, 30, 29, 28, 29, 28, 27, 27, 29,
    27, 29, 29, 28, 31, 29, 29, 26, 29, 28, 28, 29, 29, 29, 28, 29,
    29, 28, 29, 28, 28, 29, 29, 30, 31, 26, 29, 31, 28, 28, 29, 30,
    29, 29, 31, 28, 26, 29, 28, 29, 30, 29, 29, 29, 28, 29, 29, 28,
    28, 28, 28, 29, 29, 29, 29, 29, 29, 28, 28, 29, 28, 28, 30, 31,
    29, 29, 31, 29, 28, 29, 30, 30, 31, 26, 29, 31, 29, 29, 29, 28,
    29, 28, 29, 29, 28, 30, 29, 29, 29, 30, 28, 29, 29, 28, 28, 29,
    29, 29, 29, 28, 29, 29, 29, 29, 31, 29, 29, 29, 29, 29, 31, 29,
    26, 31, 30, 29, 29, 29, 28, 29, 28, 28, 29, 28, 29, 29, 29, 29,
    30, 29, 29, 28, 29, 30, 29, 29, 28, 28, 28, 29, 28, 27, 26, 27,
    27, 25, 25, 26, 24, 24, 23, 24, 24, 23, 22, 23, 23, 29, 28, 29,
    28, 27, 26, 27, 27, 26, 25, 26, 24, 25, 24, 25, 24, 24, 23, 24,
    23, 29, 28, 29, 30, 28, 27, 27, 28, 26, 25, 26, 25, 25, 24, 25,
    25, 24, 23, 24, 24, 27, 27, 29, 29, 27, 25, 26, 26, 25, 25, 26,
    25, 24, 23, 24, 24, 26, 26, 28, 27, 26, 25, 26, 25, 25, 24, 25,
    26, 26, 26, 28, 26, 25, 24, 25, 24, 25, 25, 28, 26, 29, 28, 27,
    30, 28, 26, 28, 28, 26, 25, 26, 25, 25, 24, 25, 24, 24, 23, 24,
    23, 29, 28, 29, 30, 28, 27, 29, 28, 27, 26, 26, 25, 25, 24, 25,
    24, 24, 23, 24, 23, 29, 27, 29, 27, 26, 27, 27, 25, 25, 26, 26,
    24, 24, 24, 25, 28, 28, 29, 27, 26, 27, 27, 26, 25, 26, 26, 25,
    24, 25, 25, 27, 27, 29, 28, 27, 25, 26, 26, 25, 24, 25, 27, 26,
    26, 29, 27, 26, 24, 25, 27, 25, 25, 29, 27, 27, 28, 27, 29, 27,
    26, 27, 26, 25, 24, 25, 25, 24, 23, 24, 24, 26, 28, 28, 26, 27,
    26, 27, 26, 26, 25, 26, 25, 24, 23, 25, 24, 28, 28, 28, 27, 27,
    28, 27, 26, 25, 26, 26, 25, 24, 25, 25, 28, 27, 28, 27, 26, 26,
    27, 26, 25, 24, 25, 25, 28, 27, 28, 29, 27, 26, 27, 29, 25, 25,
    26, 27, 27, 26, 28, 28, 26, 25, 26, 28, 26, 26, 28, 27, 27, 27,
    27, 27, 26, 25, 26, 26, 25, 24, 25, 24, 27, 27, 27, 27, 26, 25,
    27, 26, 25, 24, 25, 25, 26, 25, 28, 29, 27, 26, 27, 26, 25, 24,
    25, 26, 28, 27, 28, 26, 27, 26, 28, 28, 26, 25, 26, 26, 28, 26,
    28, 26, 25, 26, 27, 27, 28, 27, 25, 26, 27, 26, 26, 26, 26, 26,
    26, 25, 24, 26, 25, 27, 27, 27, 26, 26, 25, 26, 25, 27, 27, 27,
    28, 26, 25, 26, 27, 25, 27, 25, 26, 26, 25, 27, 24, 27, 27, 27,
    27, 26, 27, 27, 26, 27, 27, 27, 28, 26, 25, 26, 26, 26, 26, 26,
    26, 26, 26, 26, 27, 27, 26, 27, 25, 27, 27, 25, 27, 27, 27, 27,
    29, 28, 27, 28, 29, 26, 26, 27, 26, 25, 24, 25, 25, 24, 23, 24,
    24, 28, 28, 28, 29, 29, 27, 26, 27, 26, 25, 25, 26, 25, 24, 23,
    24, 24, 29, 28, 29, 27, 26, 27, 27, 26, 25, 26, 26, 25, 24, 25,
    25, 29, 28, 30, 28, 27, 27, 27, 26, 25, 26, 26, 25, 24, 25, 25,
    27, 27, 29, 29, 27, 25, 26, 29, 25, 25, 26, 27, 26, 26, 28, 28,
    26, 25, 26, 26, 26, 26, 28, 27, 28, 28, 28, 29, 27, 26, 28, 26,
    26, 25, 26, 25, 24, 24, 25, 24, 29, 28, 29, 27, 28, 26, 28, 26,
    26, 25, 26, 25, 25, 24, 25, 24, 29, 28, 29, 28, 27, 29, 27, 27,
    26, 26, 27, 25, 24, 25, 25, 29, 27, 29, 27, 27, 26, 27, 27, 25,
    25, 26, 25, 28, 28, 29, 30, 27, 26, 27, 28, 26, 25, 26, 27, 27,
    27, 26, 28, 27, 25, 26, 26, 26, 26, 29, 28, 27, 28, 27, 28, 26,
    25, 27, 26, 25, 24, 25, 25, 27, 28, 27, 28, 27, 26, 27, 26, 25,
    24, 25, 25, 28, 28, 28, 28, 27, 26, 27, 26, 26, 25, 26, 27, 28,
    26, 28, 30, 27, 27, 28, 28, 26, 25, 26, 24, 28, 27, 28, 26, 26,
    27, 28, 27, 28, 27, 26, 27, 27, 26, 28, 27, 26, 27, 27, 26, 25,
    26, 25, 27, 27, 27, 27, 26, 25, 26, 26, 27, 27, 27, 28, 26, 25,
    27, 27, 26, 27, 26, 26, 27, 26, 27, 27, 28, 27, 28, 27, 26, 28,
    28, 26, 28, 27, 27, 28, 26, 26, 26, 26, 26, 26, 26, 26, 27, 27,
    27, 28, 27, 27, 27, 25, 25, 27, 25, 27, 27, 27, 28, 29, 30, 28,
    27, 28, 27, 26, 25, 26, 26, 25, 24, 25, 24, 29, 27, 30, 28, 27,
    28, 27, 26, 26, 27, 26, 25, 24, 25, 24, 28, 28, 28, 29, 28, 27,
    26, 27, 27, 25, 25, 26, 26, 29, 28, 29, 28, 27, 26, 27, 27, 26,
    25, 26, 26, 29, 28, 29, 30, 28, 27, 27, 30, 26, 25, 26, 28, 27,
    27, 29, 29, 27, 25, 26, 27, 26, 26, 28, 29, 28, 28, 28, 28, 27,
    26, 28, 27, 25, 25, 25, 25, 28, 28, 28, 28, 27, 26, 28, 27, 26,
    25, 26, 25, 29, 26, 29, 30, 28, 26, 28, 26, 26, 25, 26, 27, 29,
    28, 29, 27, 28, 27, 29, 28, 27, 26, 26, 25, 29, 27, 29, 27, 26,
    27, 28, 28, 29, 27, 26, 27, 27, 27, 29, 27, 27, 27, 27, 26, 25,
    26, 26, 27, 28, 27, 27, 26, 25, 27, 26, 27, 28, 27, 29, 27, 26,
    27, 28, 26, 28, 26, 26, 27, 26, 27, 25, 28, 26, 28, 27, 27, 28,
    28, 27, 28, 28, 27, 28, 26, 26, 26, 26, 27, 26, 27, 26, 27, 27,
    27, 28, 27, 27, 27, 26, 26, 27, 26, 28, 27, 28, 28, 28, 30, 27,
    27, 28, 27, 26, 25, 26, 26, 28, 29, 30, 28, 27, 28, 28, 26, 25,
    26, 26, 29, 29, 28, 27, 28, 27, 26, 26, 27, 27, 28, 28, 28, 29,
    29, 27, 26, 27, 25, 29, 28, 29, 27, 26, 27, 29, 28, 30, 28, 27,
    27, 27, 27, 29, 28, 27, 28, 28, 27, 25, 27, 26, 28, 28, 28, 28,
    27, 26, 28, 26, 28, 28, 28, 29, 27, 26, 28, 28, 29, 26, 27, 29,
    28, 26, 28, 26, 29, 28, 29, 28, 27, 29, 29, 27, 29, 28, 28, 29,
    26, 27, 26, 27, 27, 27, 27, 27, 27, 28, 27, 29, 27, 28, 27, 29,
    26, 28, 26, 28, 28, 28, 28, 28, 28, 27, 26, 27, 27, 28, 28, 28,
    27, 27, 28, 27, 28, 29, 30, 28, 27, 28, 29, 27, 27, 27, 28, 27,
    28, 26, 28, 28, 28, 29, 29, 28, 29, 29, 28, 29, 27, 27, 27, 27,
    28, 27, 28, 27, 28, 28, 28, 29, 28, 28, 28, 27, 29, 28, 27, 29,
    28, 29, 27, 28, 28, 28, 28, 28, 28, 28, 28, 28, 29, 30, 27, 29,
    28, 29, 29, 29, 27, 29, 27, 26, 27, 28, 26, 26, 26, 25, 25, 25,
    25, 24, 24, 24, 24, 23, 29, 29, 29, 29, 29, 27, 27, 28, 28, 26,
    26, 26, 25, 25, 25, 25, 25, 24, 24, 24, 24, 29, 26, 31, 26, 27,
    28, 31, 27, 26, 27, 26, 26, 25, 26, 26, 25, 24, 25, 25, 24, 28,
    30, 27, 27, 27, 26, 26, 26, 24, 26, 25, 25, 25, 25, 24, 24, 28,
    27, 26, 26, 26, 25, 25, 24, 26, 26, 24, 27, 26, 25, 26, 27, 24,
    24, 27, 29, 29, 27, 27, 29, 28, 28, 27, 27, 26, 27, 26, 26, 25,
    26, 25, 25, 24, 25, 24, 29, 29, 29, 29, 29, 29, 27, 26, 27, 26,
    26, 26, 26, 25, 25, 25, 25, 24, 29, 29, 29, 29, 27, 27, 28, 27,
    26, 26, 26, 26, 25, 25, 25, 25, 29, 26, 30, 26, 27, 28, 27, 27,
    26, 25, 26, 26, 25, 26, 25, 24, 28, 29, 27, 27, 27, 27, 26, 26,
    24, 27, 24, 27, 28, 27, 26, 26, 26, 24, 27, 27, 29, 31, 29, 28,
    30, 28, 28, 28, 27, 26, 26, 27, 26, 25, 25, 25, 25, 30, 31, 26,
    29, 30, 29, 28, 28, 28, 27, 26, 27, 26, 26, 25, 26, 25, 29, 29,
    29, 29, 29, 27, 26, 27, 28, 26, 26, 26, 27, 29, 29, 29, 29, 29,
    27, 27, 28, 28, 26, 26, 26, 27, 29, 29, 29, 28, 27, 28, 31, 27,
    26, 25, 29, 27, 28, 30, 27, 27, 27, 30, 27, 24, 30, 29, 31, 29,
    28, 28, 28, 28, 28, 27, 26, 25, 26, 26, 28, 31, 29, 28, 28, 28,
    28, 28, 28, 26, 26, 27, 26, 30, 29, 29, 27, 29, 28, 28, 29, 27,
    26, 27, 27, 29, 29, 29, 29, 27, 29, 27, 26, 27, 27, 29, 29, 29,
    29, 27, 27, 28, 30, 29, 29, 28, 26, 27, 28, 30, 27, 28, 30, 29,
    29, 29, 28, 29, 28, 27, 27, 27, 29, 29, 29, 28, 29, 28, 28, 28,
    28, 28, 31, 29, 28, 28, 28, 28, 28, 29, 29, 29, 26, 27, 30, 29,
    28, 28, 27, 29, 29, 29, 27, 29, 29, 29, 29, 29, 26, 28, 29, 28,
    27, 28, 29, 29, 29, 28, 28, 29, 29, 29, 28, 30, 29, 31, 29, 28,
    27, 29, 29, 27, 29, 29, 28, 29, 28, 29, 29, 30, 29, 28, 29, 30,
    26, 25, 24, 24, 23, 26, 26, 25, 25, 24, 23, 26, 24, 25, 24, 24,
    26, 24, 25, 24, 25, 23, 24, 25, 25, 25,
};
void regressor_pieces_fx(const std::int32_t (&q_q28)[7], std::int32_t (&out)[1978], fx::Status& st);

// collision threshold B_c(q, qd, qdd) of eq. 3.36 less its run-time constants, with B_Q, B_theta and theta_b folded in, the velocity terms replaced by their bound kModelBandVelocityTermBound, the cross term replaced by its bound kModelBandCrossTermBound.
// Operations: 755 add, 1092 mul, 0 neg, 0 rescale, 6 sincos, 132 abs; int64 products.
// Proven: outputs within +-15.070482464212365, |error| <= 4.0451450150928195e-06 on every output (per output: lwr4_zero_pattern_model_fx_report.json).
inline constexpr std::int8_t k_model_band_frac[7] = {
    26, 26, 27, 27, 32, 34, 41,
};
void model_band_fx(const std::int32_t (&q_q28)[7], const std::int32_t (&qd)[7], const std::int32_t (&qdd)[7], std::int32_t (&out)[7], fx::Status& st);

// [p; C(q, qd)' qd; g(q); tau; model_band] in one pass, for the detector with the model-based family.
// Operations: 1220 add, 1620 mul, 1 neg, 0 rescale, 6 sincos, 132 abs; int64 products.
// Proven: outputs within +-871.1625955586094, |error| <= 0.00038168912378398046 on every output (per output: lwr4_zero_pattern_model_fx_report.json).
inline constexpr std::int8_t k_observer_and_model_terms_frac[35] = {
    24, 24, 26, 26, 31, 33, 37, 0, 22, 22, 22, 22, 24, 26, 22, 22,
    24, 24, 29, 31, 0, 20, 20, 21, 21, 26, 28, 32, 26, 26, 27, 27,
    32, 34, 41,
};
void observer_and_model_terms_fx(const std::int32_t (&q_q28)[7], const std::int32_t (&qd)[7], const std::int32_t (&qdd)[7], std::int32_t (&out)[35], fx::Status& st);

}  // namespace tauguard::generated::lwr4_zero_pattern
