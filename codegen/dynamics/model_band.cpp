#include "tauguard/codegen/dynamics/model_band.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <stdexcept>
#include <string>

#include "tauguard/codegen/expr/evaluate.hpp"
#include "tauguard/codegen/fixed/range_analysis.hpp"

namespace tauguard::dynamics {
namespace {

// The upper ends of the proven ranges of `terms` (each >= 0) over the robot's declared
// ranges (the fixed twin clamps its inputs to them), rounded outwards once more.
std::vector<double> proven_upper_bounds(const DerivedModel& m, const std::vector<Ex>& terms, const char* what) {
  const int n = m.robot.dof();
  std::map<int, fixed::Interval> inputs;
  for (int i = 0; i < n; ++i) {
    const auto& l = m.robot.joints[static_cast<std::size_t>(i)].limits;
    inputs[i] = {l.position_min, l.position_max};
    inputs[n + i] = {-l.velocity, l.velocity};
    inputs[2 * n + i] = {-l.acceleration, l.acceleration};
  }
  const auto ranges = fixed::analyse_ranges(*m.graph, terms, inputs);
  std::vector<double> out;
  for (const Ex& c : terms) {
    const fixed::Interval& r = ranges[static_cast<std::size_t>(c.id())];
    // Every term is a sum of c |x| with c >= 0; its lower end can only be below zero by the
    // outward rounding of sums of zeros (a few denormals), anything more is a wrong term.
    if (!(r.lo >= -std::numeric_limits<double>::min()) || !std::isfinite(r.hi)) {
      throw std::logic_error(std::string(what) + ": the range [" + std::to_string(r.lo) + ", " + std::to_string(r.hi) +
                             "] is not a finite non-negative interval");
    }
    out.push_back(r.hi == 0 ? 0.0 : std::nextafter(r.hi, INFINITY));  // outward, once more
  }
  return out;
}

// Y_kj(q) theta_hat for the pieces k with B_Q[k] != 0 and kind `kind` (index k * n + j;
// zero elsewhere): one multiply-add per nonzero piece entry.
std::vector<Ex> piece_rows_theta(DerivedModel& m, const std::vector<double>& b_q, int kind) {
  Graph& g = *m.graph;
  const std::size_t n = static_cast<std::size_t>(m.robot.dof());
  const std::vector<Ex>& entries = m.function("regressor_pieces").outputs;
  std::vector<Ex> rows(m.piece_factors.size() * n, g.zero());
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const auto& pe = m.piece_entries[e];
    const std::size_t k = static_cast<std::size_t>(pe.piece);
    if (b_q[k] == 0 || m.piece_factors[k].kind != kind) continue;  // the constant 1 of Q, exactly known components
    Ex& row = rows[k * n + static_cast<std::size_t>(pe.row)];
    row = row + g.constant(m.base.values(static_cast<Eigen::Index>(pe.col))) * entries[e];
  }
  return rows;
}

// The qdd part of the first sum reads M(q) instead of Y_k(q) theta_hat (k = qdd_i). They are
// the same numbers by construction (M qdd is the qdd-linear part of Y_b theta_hat); this
// checks it at a few positions spread over the declared box, so that a base-parameter set
// that did not reproduce the model's M could not silently change B_c.
void check_mass_matrix_is_the_qdd_pieces(DerivedModel& m, const std::vector<double>& b_q) {
  const int n = m.robot.dof();
  const std::vector<Ex> rows = piece_rows_theta(m, b_q, 0);
  const std::vector<Ex>& mass = m.function("mass_matrix").outputs;
  std::vector<Ex> both;
  std::vector<std::pair<int, int>> at;  // (piece row index, mass matrix index)
  for (int i = 0; i < n; ++i) {
    if (b_q[static_cast<std::size_t>(i)] == 0) continue;
    for (int j = 0; j < n; ++j) {
      at.push_back({static_cast<int>(both.size()), static_cast<int>(both.size()) + 1});
      both.push_back(rows[static_cast<std::size_t>(i * n + j)]);
      both.push_back(mass[static_cast<std::size_t>(j * n + i)]);
    }
  }
  if (both.empty()) return;
  expr::Evaluator ev(*m.graph, both);
  for (int s = 0; s < 4; ++s) {
    std::vector<double> x(static_cast<std::size_t>(3 * n), 0.0);
    for (int i = 0; i < n; ++i) {
      const auto& l = m.robot.joints[static_cast<std::size_t>(i)].limits;
      const double u = std::fmod(0.137 + 0.618034 * (s + 1) + 0.377 * i, 1.0);  // deterministic, spread out
      x[static_cast<std::size_t>(i)] = l.position_min + u * (l.position_max - l.position_min);
    }
    const auto v = ev.run(x);
    double scale = 0;
    for (double y : v) scale = std::max(scale, std::abs(y));
    for (const auto& [a, b] : at) {
      if (std::abs(v[static_cast<std::size_t>(a)] - v[static_cast<std::size_t>(b)]) > 1e-9 * (1 + scale)) {
        throw std::logic_error("model_band_outputs: Y_k(q) theta_b (k = qdd) differs from M(q) by " +
                               std::to_string(v[static_cast<std::size_t>(a)] - v[static_cast<std::size_t>(b)]));
      }
    }
  }
}

}  // namespace

std::vector<double> cross_term_bounds(const DerivedModel& m, const std::vector<Ex>& cross) {
  return proven_upper_bounds(m, cross, "cross_term_bounds");
}

std::vector<double> velocity_term_bounds(const DerivedModel& m, const std::vector<Ex>& velocity) {
  return proven_upper_bounds(m, velocity, "velocity_term_bounds");
}

std::vector<Ex> model_band_cross_terms(DerivedModel& m, const std::vector<double>& b_q, const std::vector<double>& b_theta) {
  Graph& g = *m.graph;
  const int n = m.robot.dof();
  const std::vector<Ex>& entries = m.function("regressor_pieces").outputs;
  if (b_q.size() != m.piece_factors.size() || b_theta.size() != m.base.independent.size()) {
    throw std::invalid_argument("model_band_cross_terms: wrong number of bounds");
  }
  std::vector<Ex> cross(static_cast<std::size_t>(n), g.zero());
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const auto& pe = m.piece_entries[e];
    const double c = b_q[static_cast<std::size_t>(pe.piece)] * b_theta[static_cast<std::size_t>(pe.col)];
    if (c != 0) cross[static_cast<std::size_t>(pe.row)] = cross[static_cast<std::size_t>(pe.row)] + g.constant(c) * expr::abs(entries[e]);
  }
  return cross;
}

std::vector<Ex> model_band_velocity_terms(DerivedModel& m, const std::vector<double>& b_q) {
  Graph& g = *m.graph;
  const std::size_t n = static_cast<std::size_t>(m.robot.dof());
  if (b_q.size() != m.piece_factors.size()) throw std::invalid_argument("model_band_velocity_terms: wrong number of bounds");
  std::vector<Ex> products = piece_rows_theta(m, b_q, 1), squares = piece_rows_theta(m, b_q, 2);
  std::vector<Ex> out(n, g.zero());
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t k = 0; k < m.piece_factors.size(); ++k) {
      const int kind = m.piece_factors[k].kind;
      if (b_q[k] == 0 || (kind != 1 && kind != 2)) continue;
      const Ex row = (kind == 1 ? products : squares)[k * n + j];
      out[j] = out[j] + g.constant(b_q[k]) * expr::abs(row);
    }
  }
  return out;
}

std::vector<Ex> model_band_outputs(DerivedModel& m, const std::vector<double>& b_q, const std::vector<double>& b_theta,
                                   robot::ModelBand::CrossTerm cross_term, std::vector<double>* cross_bound,
                                   robot::ModelBand::VelocityTerms velocity_terms, std::vector<double>* velocity_bound) {
  Graph& g = *m.graph;
  const int n = m.robot.dof();
  const std::size_t nb = m.base.independent.size();
  const std::size_t l = m.piece_factors.size();
  if (b_q.size() != l) {
    throw std::invalid_argument("model_band_outputs: " + std::to_string(b_q.size()) + " B_Q for " + std::to_string(l) +
                                " components of Q");
  }
  if (b_theta.size() != nb) {
    throw std::invalid_argument("model_band_outputs: " + std::to_string(b_theta.size()) + " B_theta for " +
                                std::to_string(nb) + " base parameters");
  }
  for (double v : b_q) {
    if (!(v >= 0) || !std::isfinite(v)) throw std::invalid_argument("model_band_outputs: B_Q must be finite and >= 0");
  }
  for (double v : b_theta) {
    if (!(v >= 0) || !std::isfinite(v)) throw std::invalid_argument("model_band_outputs: B_theta must be finite and >= 0");
  }
  const std::vector<Ex>& regressor = m.function("base_regressor").outputs;
  const std::vector<Ex>& mass = m.function("mass_matrix").outputs;  // row-major n x n
  check_mass_matrix_is_the_qdd_pieces(m, b_q);

  std::vector<Ex> velocity = model_band_velocity_terms(m, b_q);
  if (velocity_bound) velocity_bound->clear();
  if (velocity_terms == robot::ModelBand::VelocityTerms::bound) {
    const auto bounds = velocity_term_bounds(m, velocity);
    for (std::size_t j = 0; j < velocity.size(); ++j) velocity[j] = g.constant(bounds[j]);
    if (velocity_bound) *velocity_bound = bounds;
  }
  std::vector<Ex> cross = model_band_cross_terms(m, b_q, b_theta);
  if (cross_bound) cross_bound->clear();
  if (cross_term == robot::ModelBand::CrossTerm::bound) {
    const auto bounds = cross_term_bounds(m, cross);
    for (std::size_t j = 0; j < cross.size(); ++j) cross[j] = g.constant(bounds[j]);
    if (cross_bound) *cross_bound = bounds;
  }
  std::vector<Ex> out;
  for (int j = 0; j < n; ++j) {
    Ex sum = g.zero();
    for (int i = 0; i < n; ++i) {  // Q_i = qdd_i: Y_ij theta_hat = M_ji
      const double b = b_q[static_cast<std::size_t>(i)];
      if (b != 0) sum = sum + g.constant(b) * expr::abs(mass[static_cast<std::size_t>(j * n + i)]);
    }
    sum = sum + velocity[static_cast<std::size_t>(j)];
    sum = sum + cross[static_cast<std::size_t>(j)];
    for (std::size_t p = 0; p < nb; ++p) {
      if (b_theta[p] == 0) continue;
      sum = sum + g.constant(b_theta[p]) * expr::abs(regressor[static_cast<std::size_t>(j) * nb + p]);
    }
    out.push_back(sum);
  }
  return out;
}

void add_model_band(DerivedModel& m, const robot::ModelBand& band) {
  if (band.robot != m.robot.name) {
    throw robot::DescriptionError(band.file + ": robot: '" + band.robot + "' is not the model's robot '" + m.robot.name + "'");
  }
  m.band_b_q = band.b_q();
  m.band_b_theta = band.b_theta(m.base.values);
  auto outputs = model_band_outputs(m, m.band_b_q, m.band_b_theta, band.cross_term, &m.band_cross_term_bound,
                                    band.velocity_terms, &m.band_velocity_term_bound);
  const bool bounded = band.cross_term == robot::ModelBand::CrossTerm::bound;
  const bool velocity_bounded = band.velocity_terms == robot::ModelBand::VelocityTerms::bound;
  m.functions.push_back({"model_band",
                         std::string("collision threshold B_c(q, qd, qdd) of eq. 3.36 less its run-time constants, with "
                                     "B_Q, B_theta and theta_b folded in") +
                             (velocity_bounded ? ", the velocity terms replaced by their bound kModelBandVelocityTermBound" : "") +
                             (bounded ? ", the cross term replaced by its bound kModelBandCrossTermBound" : ""),
                         true, true, std::move(outputs)});
  // What the detector needs every cycle with the model-based family, in one function: the
  // graph is hash-consed, so the band, the inverse dynamics and the observer's terms share
  // their sines, cosines, rotations and products (for the LWR 3 901 operations and 6
  // sin/cos, against 4 208 and 18 in the three functions).
  std::vector<Ex> all = m.function("observer_terms").outputs;
  for (const char* f : {"inverse_dynamics", "model_band"}) {
    const auto& o = m.function(f).outputs;
    all.insert(all.end(), o.begin(), o.end());
  }
  m.functions.push_back({"observer_and_model_terms",
                         "[p; C(q, qd)' qd; g(q); tau; model_band] in one pass, for the detector with the model-based "
                         "family",
                         true, true, std::move(all)});
}

}  // namespace tauguard::dynamics
