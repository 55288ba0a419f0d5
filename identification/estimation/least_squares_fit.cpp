#include "tauguard/identification/estimation/least_squares_fit.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "tauguard/calibration/fit/fits/decompositions.hpp"

namespace tauguard::identification {

LeastSquaresFit fit_least_squares(RegressionAccumulator& data, const std::vector<int>& columns,
                                  const std::vector<std::string>& all_names, const IdentifiabilityOptions& options) {
  const int p = data.columns();
  const auto s = static_cast<Eigen::Index>(columns.size());
  if (s == 0) throw std::invalid_argument("least squares: no columns to fit");
  if (data.rows() <= s) {
    throw std::invalid_argument("least squares: " + std::to_string(data.rows()) + " equations for " + std::to_string(s) +
                                " parameters; record more data");
  }
  const Eigen::MatrixXd& r = data.triangle();
  Eigen::MatrixXd a(p + 1, s);
  LeastSquaresFit f;
  f.columns = columns;
  for (Eigen::Index i = 0; i < s; ++i) {
    const int c = columns[static_cast<std::size_t>(i)];
    if (c < 0 || c >= p) throw std::invalid_argument("least squares: column " + std::to_string(c) + " out of range");
    a.col(i) = r.col(c);
    f.names.push_back(all_names[static_cast<std::size_t>(c)]);
  }
  const Eigen::VectorXd b = r.col(p);

  f.identifiability = check_identifiability(a, f.names, options);
  if (!f.identifiability.identifiable) throw IdentifiabilityError(f.identifiability);

  // Column-pivoting QR: a = Q R_a P^T. Full rank is established above.
  const linalg::PivotedLeastSquares qr = linalg::pivoted_least_squares(a, b);
  f.estimate = qr.x;
  f.rows = data.rows();
  f.residual_sum_of_squares = (a * f.estimate - b).squaredNorm();
  f.residual_variance = f.residual_sum_of_squares / static_cast<double>(data.rows() - s);

  // (a^T a)^-1 = P R_a^-1 R_a^-T P^T.
  f.covariance = f.residual_variance * qr.gram_inverse;
  f.standard_error = f.covariance.diagonal().cwiseSqrt();
  f.t_statistic = f.estimate.cwiseQuotient(f.standard_error);

  // Relative weights from the moments of the chosen columns and y.
  Eigen::MatrixXd gram_full = r.transpose() * r;
  std::vector<int> with_y = columns;
  with_y.push_back(p);
  Eigen::MatrixXd gram(s + 1, s + 1);
  Eigen::VectorXd sums(s + 1);
  for (Eigen::Index i = 0; i <= s; ++i) {
    const int ci = with_y[static_cast<std::size_t>(i)];
    sums[i] = ci == p ? data.y_sum() : data.column_sums()[ci];
    for (Eigen::Index j = 0; j <= s; ++j) gram(i, j) = gram_full(ci, with_y[static_cast<std::size_t>(j)]);
  }
  f.weights = relative_weights_from_moments(gram, sums, data.rows());
  return f;
}

LeastSquaresFit fit_least_squares(RegressionAccumulator& data, const std::vector<std::string>& all_names,
                                  const IdentifiabilityOptions& options) {
  std::vector<int> all(static_cast<std::size_t>(data.columns()));
  std::iota(all.begin(), all.end(), 0);
  return fit_least_squares(data, all, all_names, options);
}

}  // namespace tauguard::identification
