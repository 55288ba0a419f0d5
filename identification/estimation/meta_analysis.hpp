// Segment-wise meta-analysis (Section 2.3.3: the 30 minutes were fitted one minute at a
// time and the results combined, which by [18] equals one regression on all the data).
// Each segment is fitted on its own; the combination adds the segments' information,
// their triangles R_i (R_i^T R_i = W_i^T W_i, the normal-equation matrices, i.e. the
// inverse covariances up to sigma_i^2) and R_i-projected right-hand sides, so that the
// combined estimate is sum(W_i^T W_i)^-1 sum(W_i^T W_i theta_i) and the combined residual
// is sum RSS_i plus the spread of the theta_i: exactly the one regression on all data.
// The relative weights combine through the same additive moments.
#pragma once

#include <vector>

#include "tauguard/identification/estimation/least_squares_fit.hpp"

namespace tauguard::identification {

struct SegmentFits {
  std::vector<LeastSquaresFit> segments;  // each segment alone (empty entry: not identifiable alone)
  std::vector<std::string> segment_errors;  // why a segment could not be fitted alone, or empty
  LeastSquaresFit combined;
};

// The segments' accumulators (same layout); they are merged into a copy, not changed.
SegmentFits meta_analysis(std::vector<RegressionAccumulator>& segments, const std::vector<std::string>& names,
                          const IdentifiabilityOptions& options = {});

// The classical fixed-effect combination from the segments' fits alone (estimate,
// covariance, RSS, rows): A_i = sigma_i^2 Cov_i^-1 = W_i^T W_i, theta = (sum A_i)^-1
// sum A_i theta_i, RSS = sum RSS_i + sum (theta_i - theta)^T A_i (theta_i - theta), the
// covariance RSS / (rows - p) (sum A_i)^-1. Every segment must have been identifiable.
// It equals meta_analysis()'s combined fit to rounding (a test checks it), without needing
// the segments' data: the results of separate sessions can be pooled.
struct CombinedEstimate {
  Eigen::VectorXd estimate;
  Eigen::MatrixXd covariance;
  double residual_sum_of_squares = 0;
  long rows = 0;
};
CombinedEstimate combine_segment_fits(const std::vector<LeastSquaresFit>& fits);

}  // namespace tauguard::identification
