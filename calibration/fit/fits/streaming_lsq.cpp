#include "tauguard/calibration/fit/fits/streaming_lsq.hpp"

#include <cmath>
#include <stdexcept>

#include "tauguard/calibration/fit/fits/decompositions.hpp"

namespace tauguard::calibration {

StreamingLeastSquares::StreamingLeastSquares(int unknowns, int block_rows)
    : p_(unknowns), block_(block_rows, unknowns + 1), r_(Eigen::MatrixXd::Zero(unknowns + 1, unknowns + 1)) {
  if (unknowns < 1 || block_rows < 1) throw std::invalid_argument("least squares: need unknowns and a block");
}

void StreamingLeastSquares::add(const double* x, double y) {
  for (int c = 0; c < p_; ++c) block_(pending_, c) = x[c];
  block_(pending_, p_) = y;
  ++rows_;
  if (++pending_ == block_.rows()) reduce();
}

// [R; B] = Q [R'; 0] with R' upper triangular: R'^T R' = R^T R + B^T B, so R' carries
// everything the rows seen so far say about theta (and the last column, Q^T y).
void StreamingLeastSquares::reduce() {
  if (pending_ == 0) return;
  Eigen::MatrixXd stacked(p_ + 1 + pending_, p_ + 1);
  stacked.topRows(p_ + 1) = r_;
  stacked.bottomRows(pending_) = block_.topRows(pending_);
  r_ = linalg::qr_triangle(stacked);
  pending_ = 0;
}

StreamingLeastSquares::Solution StreamingLeastSquares::solve() {
  reduce();
  const Eigen::MatrixXd a = r_.topLeftCorner(p_, p_);
  const Eigen::VectorXd b = r_.col(p_).head(p_);
  Solution s;
  Eigen::Index rank = 0;
  s.theta = linalg::pivoted_qr_solve(a, b, &rank);
  s.rank = static_cast<int>(rank);
  // |X theta - y|^2 = |R_a theta - b|^2 + r_(p,p)^2: the part of y no combination reaches.
  s.residual_norm = std::sqrt((a * s.theta - b).squaredNorm() + r_(p_, p_) * r_(p_, p_));
  return s;
}

}  // namespace tauguard::calibration
