#include "tauguard/identification/regression/regression_accumulator.hpp"

#include <stdexcept>

namespace tauguard::identification {

RegressionAccumulator::RegressionAccumulator(int columns, int dof)
    : p_(columns),
      dof_(dof),
      lsq_(columns),
      column_sums_(Eigen::VectorXd::Zero(columns)),
      joint_energy_(Eigen::MatrixXd::Zero(dof, columns)) {
  if (dof < 1) throw std::invalid_argument("regression: need at least one joint");
}

void RegressionAccumulator::add_row(const double* x, double y, int joint) {
  lsq_.add(x, y);
  ++rows_;
  for (int c = 0; c < p_; ++c) {
    column_sums_[c] += x[c];
    joint_energy_(joint, c) += x[c] * x[c];
  }
  y_sum_ += y;
}

void RegressionAccumulator::add_sample(const double* rows, const double* tau) {
  for (int j = 0; j < dof_; ++j) add_row(rows + static_cast<std::ptrdiff_t>(j) * p_, tau[j], j);
}

void RegressionAccumulator::merge(RegressionAccumulator& other) {
  if (other.p_ != p_ || other.dof_ != dof_) throw std::invalid_argument("regression: merging accumulators of different layouts");
  const Eigen::MatrixXd r = other.triangle();
  Eigen::VectorXd row(p_);
  for (int i = 0; i <= p_; ++i) {
    row = r.row(i).head(p_).transpose();
    lsq_.add(row.data(), r(i, p_));
  }
  rows_ += other.rows_;
  column_sums_ += other.column_sums_;
  y_sum_ += other.y_sum_;
  joint_energy_ += other.joint_energy_;
}

}  // namespace tauguard::identification
