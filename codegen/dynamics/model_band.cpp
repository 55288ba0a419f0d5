#include "dynamics/model_band.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "fixed/range_analysis.hpp"

namespace tauguard::dynamics {

std::vector<double> cross_term_bounds(const DerivedModel& m, const std::vector<Ex>& cross) {
  // The robot's declared ranges (the fixed twin clamps its inputs to them); the cross term
  // reads q only, but every input gets its range.
  const int n = m.robot.dof();
  std::map<int, fixed::Interval> inputs;
  for (int i = 0; i < n; ++i) {
    const auto& l = m.robot.joints[static_cast<std::size_t>(i)].limits;
    inputs[i] = {l.position_min, l.position_max};
    inputs[n + i] = {-l.velocity, l.velocity};
    inputs[2 * n + i] = {-l.acceleration, l.acceleration};
  }
  const auto ranges = fixed::analyse_ranges(*m.graph, cross, inputs);
  std::vector<double> out;
  for (const Ex& c : cross) {
    const fixed::Interval& r = ranges[static_cast<std::size_t>(c.id())];
    if (!(r.lo >= 0) || !std::isfinite(r.hi)) {
      throw std::logic_error("cross_term_bounds: the cross term's range [" + std::to_string(r.lo) + ", " +
                             std::to_string(r.hi) + "] is not a finite non-negative interval");
    }
    out.push_back(r.hi == 0 ? 0.0 : std::nextafter(r.hi, INFINITY));  // outward, once more
  }
  return out;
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

std::vector<Ex> model_band_outputs(DerivedModel& m, const std::vector<double>& b_q, const std::vector<double>& b_theta,
                                   robot::ModelBand::CrossTerm cross_term, std::vector<double>* cross_bound) {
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
  // The pieces' nonzero entries, as regressor_pieces emits them (k major, then row, then column).
  const std::vector<Ex>& entries = m.function("regressor_pieces").outputs;
  const std::vector<Ex>& regressor = m.function("base_regressor").outputs;
  std::vector<Ex> piece_row_theta(l * static_cast<std::size_t>(n), g.zero());  // Y_kj theta_hat
  std::vector<Ex> cross = model_band_cross_terms(m, b_q, b_theta);
  if (cross_bound) cross_bound->clear();
  if (cross_term == robot::ModelBand::CrossTerm::bound) {
    const auto bounds = cross_term_bounds(m, cross);
    for (std::size_t j = 0; j < cross.size(); ++j) cross[j] = g.constant(bounds[j]);
    if (cross_bound) *cross_bound = bounds;
  }
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const auto& pe = m.piece_entries[e];
    const std::size_t k = static_cast<std::size_t>(pe.piece), j = static_cast<std::size_t>(pe.row),
                      p = static_cast<std::size_t>(pe.col);
    if (b_q[k] == 0) continue;  // the constant 1 of Q, and any exactly known component
    Ex& row = piece_row_theta[k * static_cast<std::size_t>(n) + j];
    row = row + g.constant(m.base.values(static_cast<Eigen::Index>(p))) * entries[e];
  }
  std::vector<Ex> out;
  for (int j = 0; j < n; ++j) {
    Ex sum = g.zero();
    for (std::size_t k = 0; k < l; ++k) {
      if (b_q[k] == 0) continue;
      const Ex row = piece_row_theta[k * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)];
      sum = sum + g.constant(b_q[k]) * expr::abs(row);
    }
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
  auto outputs = model_band_outputs(m, m.band_b_q, m.band_b_theta, band.cross_term, &m.band_cross_term_bound);
  const bool bounded = band.cross_term == robot::ModelBand::CrossTerm::bound;
  m.functions.push_back({"model_band",
                         std::string("collision threshold B_c(q, qd, qdd) of eq. 3.36 less its run-time constants, with "
                                     "B_Q, B_theta and theta_b folded in") +
                             (bounded ? " and the cross term replaced by its bound kModelBandCrossTermBound" : ""),
                         true, true, std::move(outputs)});
}

}  // namespace tauguard::dynamics
