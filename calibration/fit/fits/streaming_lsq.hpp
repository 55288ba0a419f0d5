// Linear least squares min |X theta - y| over more rows than are worth holding at once
// (the velocity-based fit has one to three equations per cycle of every training log and a
// column per velocity bin), by orthogonal reduction: rows are gathered in blocks, and
// each block is folded with the running triangle R of [X y] by a Householder QR of
// [R; block]. The normal equations are never formed (their condition number would be the
// square of X's), and memory is one block plus R whatever the row count.
#pragma once

#include <Eigen/Core>

namespace tauguard::calibration {

class StreamingLeastSquares {
 public:
  explicit StreamingLeastSquares(int unknowns, int block_rows = 4096);

  // One equation x . theta = y; x has unknowns() entries.
  void add(const double* x, double y);

  struct Solution {
    Eigen::VectorXd theta;
    int rank = 0;              // numerical rank of X (column-pivoting QR of R)
    double residual_norm = 0;  // |X theta - y| at the solution
  };
  // Column-pivoting QR of the reduced triangle: a rank-deficient X gets the basic solution
  // (the dependent columns' unknowns at zero) and a rank below unknowns().
  Solution solve();

  // The (unknowns + 1)-square upper triangle R of [X y] so far (pending rows folded first):
  // R^T R = [X y]^T [X y], so it carries everything the rows say about any subset of the
  // unknowns, and the triangles of separate row sets combine by adding one's rows to the
  // other (the identification's refits and segment meta-analysis, identification/).
  const Eigen::MatrixXd& triangle() {
    reduce();
    return r_;
  }

  int unknowns() const { return p_; }
  long rows() const { return rows_; }

 private:
  void reduce();

  int p_;
  Eigen::MatrixXd block_;  // pending rows of [X y]
  int pending_ = 0;
  Eigen::MatrixXd r_;      // (p + 1) x (p + 1) upper triangle of [X y] so far
  long rows_ = 0;
};

}  // namespace tauguard::calibration
