// The thesis's iterative elimination (Section 2.3.3, Table 2.7): fit, mark as insignificant
// every parameter whose |t| and relative weight are BOTH below their thresholds (145 and
// 0.5 % of the explained variance in the thesis; the t threshold "depends on the amount of
// data available and must be determined on a case-by-case basis"), refit on the rest, and
// repeat until no parameter is marked. The final estimate is the last fit's, with the
// eliminated parameters at zero.
#pragma once

#include <string>
#include <vector>

#include "tauguard/identification/estimation/least_squares_fit.hpp"

namespace tauguard::identification {

struct EliminationOptions {
  double t_threshold = 145.0;             // |t| below this ...
  double weight_threshold_percent = 0.5;  // ... and a relative weight (percent of R^2) below this: eliminated
  int max_iterations = 20;
  std::vector<int> keep;                  // columns never eliminated (e.g. friction)
  IdentifiabilityOptions identifiability;
};

struct EliminationResult {
  std::vector<LeastSquaresFit> iterations;  // fits in order; the last one marks nothing
  // Per column of the full layout, after the last iteration:
  Eigen::VectorXd final_estimate;        // zero where eliminated
  Eigen::VectorXd final_standard_error;  // zero where eliminated
  std::vector<bool> significant;
  std::vector<int> eliminated_in;        // iteration (1-based) that eliminated the column, 0 if kept
};

// columns: the starting set (usually every column of the layout).
EliminationResult eliminate(RegressionAccumulator& data, const std::vector<int>& columns,
                            const std::vector<std::string>& all_names, const EliminationOptions& options);

// Whether one fitted column is marked insignificant by the thresholds.
bool insignificant(double t, double weight_percent, const EliminationOptions& options);

}  // namespace tauguard::identification
