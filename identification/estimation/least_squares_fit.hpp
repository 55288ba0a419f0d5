// Ordinary least squares on a subset of the regression's columns, from the accumulator's
// triangle R of [W y]: ||W_S theta - y||^2 = ||R [E_S theta; -1]||^2, so the fit of any
// subset is a small QR of R's columns S against its last column, the same estimate as a QR
// of the full data (the normal equations are never formed). The covariance is
// sigma^2 (W_S^T W_S)^-1 with sigma^2 = RSS / (rows - |S|), computed from the QR's triangle.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "tauguard/identification/estimation/identifiability.hpp"
#include "tauguard/identification/estimation/relative_weights.hpp"
#include "tauguard/identification/regression/regression_accumulator.hpp"

namespace tauguard::identification {

struct LeastSquaresFit {
  std::vector<int> columns;      // the columns fitted, in order
  std::vector<std::string> names;
  Eigen::VectorXd estimate;
  Eigen::MatrixXd covariance;    // sigma^2 (W^T W)^-1
  Eigen::VectorXd standard_error;
  Eigen::VectorXd t_statistic;   // estimate / standard_error
  RelativeWeights weights;       // Johnson's, of the fitted columns
  double residual_sum_of_squares = 0;
  double residual_variance = 0;  // sigma^2
  long rows = 0;
  Identifiability identifiability;
};

// Throws IdentifiabilityError (naming the parameters) when the columns cannot be identified
// from the data, and std::invalid_argument when there are no more rows than columns.
LeastSquaresFit fit_least_squares(RegressionAccumulator& data, const std::vector<int>& columns,
                                  const std::vector<std::string>& all_names,
                                  const IdentifiabilityOptions& options = {});

// Every column.
LeastSquaresFit fit_least_squares(RegressionAccumulator& data, const std::vector<std::string>& all_names,
                                  const IdentifiabilityOptions& options = {});

}  // namespace tauguard::identification
