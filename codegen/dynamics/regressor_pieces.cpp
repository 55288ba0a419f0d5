#include "tauguard/codegen/dynamics/regressor_pieces.hpp"

#include "tauguard/codegen/expr/calculus.hpp"

namespace tauguard::dynamics {
namespace {

std::vector<Ex> row_major(const std::vector<std::vector<Ex>>& cols, int n) {
  const std::size_t nb = cols.size();
  std::vector<Ex> out(static_cast<std::size_t>(n) * nb);
  for (std::size_t c = 0; c < nb; ++c) {
    for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i) * nb + c] = cols[c][static_cast<std::size_t>(i)];
  }
  return out;
}

}  // namespace

std::string PieceFactor::text() const {
  switch (kind) {
    case 0: return "qdd[" + std::to_string(i) + "]";
    case 1: return "qd[" + std::to_string(i) + "]*qd[" + std::to_string(j) + "]";
    case 2: return "qd[" + std::to_string(i) + "]^2";
    default: return "1";
  }
}

std::vector<PieceFactor> piece_factors(int n) {
  std::vector<PieceFactor> f;
  for (int i = 0; i < n; ++i) f.push_back({0, i, -1});
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) f.push_back({1, i, j});
  }
  for (int i = 0; i < n; ++i) f.push_back({2, i, -1});
  f.push_back({3, -1, -1});
  return f;
}

std::vector<Ex> base_regressor(SymbolicModel& model, const BaseParameterSet& base) {
  return row_major(model.regressor(model.inputs(), base.independent), model.dof());
}

std::vector<std::vector<Ex>> regressor_pieces(SymbolicModel& model, const BaseParameterSet& base) {
  Graph& g = model.graph();
  const int n = model.dof();
  // Two scratch inputs beyond the model's, used to pull bilinear terms apart.
  const int s_var = model.input_count(), t_var = model.input_count() + 1;
  std::vector<std::vector<Ex>> pieces;
  for (const PieceFactor& f : piece_factors(n)) {
    Motion m = model.zero_motion(f.kind == 3);
    if (f.kind == 0) m.qdd[static_cast<std::size_t>(f.i)] = g.one();
    if (f.kind == 2) m.qd[static_cast<std::size_t>(f.i)] = g.one();
    if (f.kind == 1) {
      m.qd[static_cast<std::size_t>(f.i)] = g.var(s_var);
      m.qd[static_cast<std::size_t>(f.j)] = g.var(t_var);
    }
    std::vector<Ex> Y = row_major(model.regressor(m, base.independent), n);
    if (f.kind == 1) {
      // Y(s e_i + t e_j) = s^2 A + t^2 B + s t C: C = d2Y/(ds dt), then s = t = 0.
      Y = expr::directional_derivative(g, Y, {{s_var, g.one()}});
      Y = expr::directional_derivative(g, Y, {{t_var, g.one()}});
      Y = expr::substitute(g, Y, {{s_var, g.zero()}, {t_var, g.zero()}});
    }
    pieces.push_back(Y);
  }
  return pieces;
}

}  // namespace tauguard::dynamics
