// The time-variant bands (eq. 5.33, 5.39) by least squares, section 5.3.3: collision-free,
// r = r_e, and the band's centre gamma h + theta x is the part of r_e that the model torque
// h and the friction regressor x explain; what is left, e, is bounded by alpha.
#include <Eigen/Core>
#include <cmath>
#include <sstream>

#include "tauguard/calibration/fit/fits/decompositions.hpp"
#include "tauguard/calibration/fit/fits/fit.hpp"
#include "tauguard/calibration/fit/fits/warning_text.hpp"

namespace tauguard::calibration {

void fit_time_variant(const std::vector<Series>& training, const JointCalibration& defaults, const FitOptions& o,
                      JointFit& out, std::vector<std::string>& warnings) {
  const int j = out.joint;
  long n = 0;
  for (const Series& s : training) n += s.rows;
  Eigen::VectorXd y(n), h(n), x(n);
  long i = 0;
  for (const Series& s : training) {
    for (int k = 0; k < s.rows; ++k, ++i) {
      y[i] = s.at(s.r, k, j);
      h[i] = s.at(s.h, k, j);
      x[i] = out.lwr ? -s.at(s.sign_lag, k, j) : s.at(s.friction_lag, k, j);
    }
  }
  out.samples = n;
  const std::string name = "joint " + std::to_string(j + 1);
  const char* theta_name = out.lwr ? "C (eq. 5.39)" : "eps_fr (eq. 5.33)";
  const char* family = detector::families::TimeVariant::kName;
  const double gamma_default = defaults.number(family, "gamma").value_or(0);
  const double theta_default = defaults.number(family, out.lwr ? "C" : "eps_fr").value_or(0);

  // Identifiability: the friction regressor needs motion (at rest it is a constant or zero,
  // indistinguishable from alpha); gamma needs h to vary.
  const double motion = out.motion_rad;  // fit() measured the joint's span
  out.theta_fitted = motion >= o.min_motion_rad && x.cwiseAbs().maxCoeff() > 0;
  if (!out.theta_fitted) {
    warnings.push_back(name + ": moves only " + warning_number(motion) + " rad (< " + warning_number(o.min_motion_rad) + "): " + theta_name +
                       " cannot be identified from these logs; it keeps its default " + warning_number(theta_default));
  }
  const double h_range = h.maxCoeff() - h.minCoeff();
  out.gamma_fitted = h_range >= o.min_h_range_Nm;
  if (!out.gamma_fitted) {
    warnings.push_back(name + ": h spans only " + warning_number(h_range) + " N m (< " + warning_number(o.min_h_range_Nm) +
                       "): gamma cannot be identified from these logs; it keeps its default " + warning_number(gamma_default));
  }
  if (out.gamma_fitted && out.theta_fitted) {
    const double cosine = std::fabs(h.dot(x)) / (h.norm() * x.norm());
    if (cosine > o.max_correlation) {
      out.theta_fitted = false;
      warnings.push_back(name + ": h and the friction regressor are collinear (|cos| = " + warning_number(cosine) + " > " +
                         warning_number(o.max_correlation) + "): " + theta_name + " cannot be separated from gamma; it keeps its default " +
                         warning_number(theta_default));
    }
  }
  out.gamma = gamma_default;
  out.theta = theta_default;
  // Least squares of the part of r the free parameters explain: the fixed ones are moved
  // to the left-hand side at their default values.
  const int cols = int(out.gamma_fitted) + int(out.theta_fitted);
  if (cols > 0) {
    Eigen::MatrixXd X(n, cols);
    Eigen::VectorXd target = y;
    int c = 0;
    if (out.gamma_fitted) X.col(c++) = h;
    else target -= gamma_default * h;
    if (out.theta_fitted) X.col(c++) = x;
    else target -= theta_default * x;
    const Eigen::VectorXd sol = linalg::pivoted_qr_solve(X, target);
    c = 0;
    if (out.gamma_fitted) out.gamma = sol[c++];
    if (out.theta_fitted) out.theta = sol[c++];
  }
  // The band must contain the training residual: alpha is the smallest half-width about
  // the fitted centre that does (the largest |e|), then the margin.
  const Eigen::VectorXd e = y - out.gamma * h - out.theta * x;
  out.alpha_cover = n > 0 ? e.cwiseAbs().maxCoeff() : 0;
  out.error_rms = n > 0 ? std::sqrt(e.squaredNorm() / static_cast<double>(n)) : 0;
  out.alpha = (1 + o.margin_for("time_variant")) * out.alpha_cover;
}

}  // namespace tauguard::calibration
