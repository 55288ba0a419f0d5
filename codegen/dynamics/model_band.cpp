#include "dynamics/model_band.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tauguard::dynamics {

std::vector<Ex> model_band_outputs(DerivedModel& m, const std::vector<double>& b_q, const std::vector<double>& b_theta) {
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
  std::vector<Ex> cross(static_cast<std::size_t>(n), g.zero());
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const auto& pe = m.piece_entries[e];
    const std::size_t k = static_cast<std::size_t>(pe.piece), j = static_cast<std::size_t>(pe.row),
                      p = static_cast<std::size_t>(pe.col);
    if (b_q[k] == 0) continue;  // the constant 1 of Q, and any exactly known component
    Ex& row = piece_row_theta[k * static_cast<std::size_t>(n) + j];
    row = row + g.constant(m.base.values(static_cast<Eigen::Index>(p))) * entries[e];
    const double c = b_q[k] * b_theta[p];
    if (c != 0) cross[j] = cross[j] + g.constant(c) * expr::abs(entries[e]);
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
  auto outputs = model_band_outputs(m, m.band_b_q, m.band_b_theta);
  m.functions.push_back({"model_band",
                         "collision threshold B_c(q, qd, qdd) of eq. 3.36 less its run-time constants, with B_Q, "
                         "B_theta and theta_b folded in",
                         true, true, std::move(outputs)});
}

}  // namespace tauguard::dynamics
