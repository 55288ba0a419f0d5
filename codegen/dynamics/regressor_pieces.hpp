// The separation of the base regressor by the rate products (thesis eq. 3.11, 3.12):
//   Y_b(q, qd, qdd) = sum_k Y_k(q) Q_k,  Q = [qdd; qd_i qd_j (i < j); qd_i^2; 1],
// with l = (n^2 + 3n + 2) / 2 pieces, each n x (number of base parameters).
#pragma once

#include <string>
#include <vector>

#include "tauguard/codegen/dynamics/base_parameters.hpp"
#include "tauguard/codegen/dynamics/symbolic_model.hpp"

namespace tauguard::dynamics {

// What Q_k is, for comments and tests: kind 0 qdd_i, 1 qd_i qd_j, 2 qd_i^2, 3 the constant 1.
struct PieceFactor {
  int kind = 0;
  int i = -1, j = -1;
  std::string text() const;  // "qdd[2]", "qd[0]*qd[3]", "qd[1]^2", "1"
};

std::vector<PieceFactor> piece_factors(int n);

// pieces[k][row * nb + col] is entry (row, col) of Y_k(q).
std::vector<std::vector<Ex>> regressor_pieces(SymbolicModel& model, const BaseParameterSet& base);

// Y_b(q, qd, qdd) as expressions, row-major n x nb.
std::vector<Ex> base_regressor(SymbolicModel& model, const BaseParameterSet& base);

}  // namespace tauguard::dynamics
