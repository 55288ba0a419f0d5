// What the stacked regression W theta = y (eq. 2.13) keeps of its data: the upper triangle R
// of [W y] (an orthogonal reduction, calibration's StreamingLeastSquares, so that 30
// minutes of a 7-joint robot never have to be held as a matrix), the row count, the column
// and y sums (with R^T R = [W y]^T [W y] they give the correlations that the relative
// weights need) and, per joint, the energy of every column in that joint's rows (which
// joints contribute to a parameter, Table 2.7). Everything here is additive over rows, so
// accumulators of separate segments merge exactly into the accumulator of all the data.
#pragma once

#include <Eigen/Core>

#include "tauguard/calibration/fit/fits/streaming_lsq.hpp"

namespace tauguard::identification {

class RegressionAccumulator {
 public:
  RegressionAccumulator(int columns, int dof);

  // One equation x . theta = y from joint `joint`'s torque (x has columns() entries).
  void add_row(const double* x, double y, int joint);
  // One sample: dof rows of x (row-major dof x columns()) and the dof torques.
  void add_sample(const double* rows, const double* tau);
  // Adds everything `other` has seen: its triangle's rows are equations that carry exactly
  // its rows' information (R^T R), and the sums add.
  void merge(RegressionAccumulator& other);

  int columns() const { return p_; }
  int dof() const { return dof_; }
  long rows() const { return rows_; }
  // The (columns + 1)-square triangle of [W y].
  const Eigen::MatrixXd& triangle() { return lsq_.triangle(); }
  const Eigen::VectorXd& column_sums() const { return column_sums_; }
  double y_sum() const { return y_sum_; }
  // dof x columns: sum of W(k, c)^2 over the rows k of each joint.
  const Eigen::MatrixXd& joint_energy() const { return joint_energy_; }

 private:
  int p_, dof_;
  calibration::StreamingLeastSquares lsq_;
  long rows_ = 0;
  Eigen::VectorXd column_sums_;
  double y_sum_ = 0;
  Eigen::MatrixXd joint_energy_;
};

}  // namespace tauguard::identification
