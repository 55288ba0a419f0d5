// The model-based collision threshold of the thesis's eq. 3.36 as expressions:
//   B_c,j = sum_k |Y_kj(q) theta_hat| B_Q[k]                         (error of Q, exact theta)
//         + sum_p sum_k |Y_kjp(q)| B_Q[k] B_theta[p]                 (both errors: the cross term)
//         + sum_p |Y_jp(q, qd, qdd)| B_theta[p]                      (error of theta, measured Q)
// with Y_k the regressor pieces (eq. 3.12), Y the base regressor and theta_hat the base
// parameters. The per-joint constants |tau_L err| + |tau_fr err| + B_d of eq. 3.36 are not
// functions of the state; the firmware adds them at run time.
#pragma once

#include <vector>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/formats/robot/model_band.hpp"

namespace tauguard::dynamics {

// B_c(q, qd, qdd), one output per joint, in the model's graph. `b_q` has one bound per
// component of Q (l of them), `b_theta` one per base parameter; both are folded in as
// constants and every term with a zero factor is left out.
//
// The first sum is split by the kind of Q_k. For k = qdd_i, Y_kj(q) theta_hat is the mass
// matrix entry M_ji(q), so that part is sum_i |M_ji| B_Q[i] on the generated mass_matrix's
// graph (about half the operations of the same numbers summed from the pieces, which
// share almost nothing with the regressor); the generator checks numerically that the
// two agree (std::logic_error otherwise). The velocity part (k = qd_i qd_j and qd_i^2,
// Coriolis and centrifugal coefficients) is summed from the pieces.
//
// With `cross_term` bound, the cross term of joint j is replaced by the constant C_j, the
// upper end of its proven range over the robot's declared position ranges (interval range
// analysis, fixed/range_analysis, rounded outwards once more): C_j >= cross term at every q
// in the declared box, so B_c stays an upper bound of the error of tau_c (eq. 3.35). The
// constants are returned in `cross_bound` when it is given. `velocity_terms` bound does the
// same for the velocity part (it reads q only), its constants V_j in `velocity_bound`.
std::vector<Ex> model_band_outputs(DerivedModel& model, const std::vector<double>& b_q,
                                   const std::vector<double>& b_theta,
                                   robot::ModelBand::CrossTerm cross_term = robot::ModelBand::CrossTerm::exact,
                                   std::vector<double>* cross_bound = nullptr,
                                   robot::ModelBand::VelocityTerms velocity_terms = robot::ModelBand::VelocityTerms::exact,
                                   std::vector<double>* velocity_bound = nullptr);

// The cross term of every joint as expressions (eq. 3.36's middle sum), and their proven
// upper bounds over the robot's declared ranges.
std::vector<Ex> model_band_cross_terms(DerivedModel& model, const std::vector<double>& b_q,
                                       const std::vector<double>& b_theta);
std::vector<double> cross_term_bounds(const DerivedModel& model, const std::vector<Ex>& cross_terms);

// The velocity part of every joint, sum over the k of qd_i qd_j and qd_i^2 of
// |Y_kj(q) theta_hat| B_Q[k], as expressions (functions of q), and their proven upper bounds.
std::vector<Ex> model_band_velocity_terms(DerivedModel& model, const std::vector<double>& b_q);
std::vector<double> velocity_term_bounds(const DerivedModel& model, const std::vector<Ex>& velocity_terms);

// Adds the generated function model_band(q, qd, qdd, out) for `band` to `model`.
void add_model_band(DerivedModel& model, const robot::ModelBand& band);

}  // namespace tauguard::dynamics
