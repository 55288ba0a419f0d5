#include "tauguard/identification/estimation/meta_analysis.hpp"

#include <stdexcept>

#include "tauguard/calibration/fit/fits/decompositions.hpp"

namespace tauguard::identification {

SegmentFits meta_analysis(std::vector<RegressionAccumulator>& segments, const std::vector<std::string>& names,
                          const IdentifiabilityOptions& options) {
  if (segments.empty()) throw std::invalid_argument("meta-analysis: no segments");
  SegmentFits out;
  RegressionAccumulator all(segments.front().columns(), segments.front().dof());
  for (auto& s : segments) {
    // A minute of data may not excite everything; the combination still can.
    try {
      out.segments.push_back(fit_least_squares(s, names, options));
      out.segment_errors.emplace_back();
    } catch (const std::exception& e) {
      out.segments.emplace_back();
      out.segment_errors.emplace_back(e.what());
    }
    all.merge(s);
  }
  out.combined = fit_least_squares(all, names, options);
  return out;
}

CombinedEstimate combine_segment_fits(const std::vector<LeastSquaresFit>& fits) {
  if (fits.empty()) throw std::invalid_argument("meta-analysis: no segment fits");
  const Eigen::Index p = fits.front().estimate.size();
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(p, p);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(p);
  std::vector<Eigen::MatrixXd> a;
  CombinedEstimate c;
  for (const auto& f : fits) {
    if (f.estimate.size() != p || f.columns != fits.front().columns) {
      throw std::invalid_argument("meta-analysis: segment fits of different parameters");
    }
    // sigma_i^2 Cov_i^-1, inverted through the (positive definite) covariance's LDLT.
    a.push_back(f.residual_variance * linalg::ldlt_solve(f.covariance, Eigen::MatrixXd(Eigen::MatrixXd::Identity(p, p))));
    info += a.back();
    rhs += a.back() * f.estimate;
    c.residual_sum_of_squares += f.residual_sum_of_squares;
    c.rows += f.rows;
  }
  c.estimate = linalg::ldlt_solve(info, rhs);
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const Eigen::VectorXd d = fits[i].estimate - c.estimate;
    c.residual_sum_of_squares += d.dot(a[i] * d);
  }
  c.covariance = c.residual_sum_of_squares / static_cast<double>(c.rows - p) * linalg::ldlt_solve(info, Eigen::MatrixXd(Eigen::MatrixXd::Identity(p, p)));
  return c;
}

}  // namespace tauguard::identification
