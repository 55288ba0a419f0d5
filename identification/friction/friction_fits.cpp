#include "tauguard/identification/friction/friction_fits.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>

#include "tauguard/calibration/fit/fits/decompositions.hpp"

namespace tauguard::identification {

CoulombViscousFit fit_coulomb_viscous(const std::vector<FrictionPoint>& points) {
  int pos = 0, neg = 0;
  for (const auto& p : points) (p.velocity > 0 ? pos : neg)++;
  if (pos < 1 || neg < 1 || points.size() < 4) {
    throw std::invalid_argument("friction fit: " + std::to_string(pos) + " points at positive and " + std::to_string(neg) +
                                " at negative velocity; need both directions and 4 points");
  }
  const auto m = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, 3);
  Eigen::VectorXd b(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto& p = points[static_cast<std::size_t>(i)];
    a(i, p.velocity > 0 ? 0 : 1) = 1.0;
    a(i, 2) = p.velocity;
    b[i] = p.torque;
  }
  const Eigen::Vector3d x = linalg::qr_solve(a, b);
  const double rss = (a * x - b).squaredNorm();
  CoulombViscousFit f;
  f.coulomb_positive = x[0];
  f.coulomb_negative = x[1];
  f.viscous = x[2];
  f.residual_rms = std::sqrt(rss / static_cast<double>(m));
  if (m > 3) {
    const Eigen::Matrix3d r = linalg::qr_triangle(a);
    const Eigen::Matrix3d rinv = r.triangularView<Eigen::Upper>().solve(Eigen::Matrix3d::Identity());
    const Eigen::Matrix3d cov = rss / static_cast<double>(m - 3) * rinv * rinv.transpose();
    f.se_coulomb_positive = std::sqrt(cov(0, 0));
    f.se_coulomb_negative = std::sqrt(cov(1, 1));
    f.se_viscous = std::sqrt(cov(2, 2));
  }
  return f;
}

double stribeck_torque(const StribeckFit& f, double v) {
  const double s = v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0);
  const double r = v / f.stribeck_velocity;
  return s * (f.coulomb + (f.stiction - f.coulomb) * std::exp(-r * r)) + f.viscous * v;
}

namespace {

// Residuals r_i(x) = tau_ss(v_i; x) - tau_i with x = (Fc, Fs, vs, sigma2) and their
// analytic Jacobian, in the form Eigen's LevenbergMarquardt expects.
struct StribeckResiduals {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

  const std::vector<FrictionPoint>* points;
  int inputs() const { return 4; }
  int values() const { return static_cast<int>(points->size()); }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    const StribeckFit f{x[0], x[1], x[2], x[3], 0, 0, false};
    for (int i = 0; i < values(); ++i) {
      const auto& p = (*points)[static_cast<std::size_t>(i)];
      r[i] = stribeck_torque(f, p.velocity) - p.torque;
    }
    return 0;
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& j) const {
    for (int i = 0; i < values(); ++i) {
      const double v = (*points)[static_cast<std::size_t>(i)].velocity;
      const double s = v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0);
      const double u = v / x[2];
      const double e = std::exp(-u * u);
      j(i, 0) = s * (1.0 - e);
      j(i, 1) = s * e;
      j(i, 2) = s * (x[1] - x[0]) * e * 2.0 * u * u / x[2];
      j(i, 3) = v;
    }
    return 0;
  }
};

}  // namespace

StribeckFit fit_stribeck(const std::vector<FrictionPoint>& points) {
  if (points.size() < 5) throw std::invalid_argument("Stribeck fit: " + std::to_string(points.size()) + " points, need 5");
  // Start: the Coulomb level from the faster half, Fs from the slowest points, vs from
  // the slowest speed that is clearly above it.
  double vmax = 0, vmin = INFINITY, tau_slow = 0;
  for (const auto& p : points) vmax = std::max(vmax, std::abs(p.velocity));
  for (const auto& p : points) {
    if (std::abs(p.velocity) < vmin) {
      vmin = std::abs(p.velocity);
      tau_slow = std::abs(p.torque);
    }
  }
  std::vector<FrictionPoint> fast;
  for (const auto& p : points) if (std::abs(p.velocity) > 0.5 * vmax) fast.push_back(p);
  double fc = 0, fv = 0;
  try {
    const CoulombViscousFit cv = fit_coulomb_viscous(fast);
    fc = 0.5 * (cv.coulomb_positive - cv.coulomb_negative);
    fv = cv.viscous;
  } catch (const std::invalid_argument&) {
    fc = tau_slow;
  }
  Eigen::VectorXd x(4);
  x << fc, std::max(tau_slow, fc), std::max(2.0 * vmin, 0.1 * vmax), fv;
  StribeckResiduals functor{&points};
  Eigen::LevenbergMarquardt<StribeckResiduals> lm(functor);
  lm.parameters.maxfev = 2000;
  const auto status = lm.minimize(x);
  StribeckFit f{x[0], x[1], std::abs(x[2]), x[3], 0, static_cast<int>(lm.iter), false};
  f.converged = status == Eigen::LevenbergMarquardtSpace::RelativeReductionTooSmall ||
                status == Eigen::LevenbergMarquardtSpace::RelativeErrorTooSmall ||
                status == Eigen::LevenbergMarquardtSpace::RelativeErrorAndReductionTooSmall ||
                status == Eigen::LevenbergMarquardtSpace::CosinusTooSmall;
  if (!f.converged || !std::isfinite(f.stribeck_velocity) || f.stribeck_velocity == 0) {
    throw std::runtime_error("Stribeck fit did not converge (status " + std::to_string(static_cast<int>(status)) +
                             "): the points may show no Stribeck dip; use the Coulomb-viscous fit");
  }
  double rss = 0;
  for (const auto& p : points) rss += std::pow(stribeck_torque(f, p.velocity) - p.torque, 2);
  f.residual_rms = std::sqrt(rss / static_cast<double>(points.size()));
  return f;
}

}  // namespace tauguard::identification
