#include "tauguard/identification/estimation/relative_weights.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "tauguard/calibration/fit/fits/decompositions.hpp"

namespace tauguard::identification {

RelativeWeights relative_weights(const Eigen::MatrixXd& rxx, const Eigen::VectorXd& rxy) {
  const Eigen::Index p = rxx.rows();
  if (rxx.cols() != p || rxy.size() != p) throw std::invalid_argument("relative weights: correlation sizes differ");
  const linalg::SymmetricEigen eig = linalg::symmetric_eigen(rxx);
  const Eigen::VectorXd lambda = eig.values;
  const Eigen::MatrixXd& v = eig.vectors;
  const double lmax = lambda.size() ? lambda.maxCoeff() : 0.0;
  Eigen::VectorXd sqrt_l(p), inv_sqrt_l(p);
  for (Eigen::Index k = 0; k < p; ++k) {
    const bool live = lambda[k] > lmax * 1e-12;
    sqrt_l[k] = live ? std::sqrt(lambda[k]) : 0.0;
    inv_sqrt_l[k] = live ? 1.0 / sqrt_l[k] : 0.0;
  }
  const Eigen::MatrixXd lam = v * sqrt_l.asDiagonal() * v.transpose();
  const Eigen::VectorXd beta = v * inv_sqrt_l.asDiagonal() * v.transpose() * rxy;
  RelativeWeights w;
  w.raw = lam.cwiseAbs2() * beta.cwiseAbs2();
  w.r_squared = w.raw.sum();
  w.percent = w.r_squared > 0 ? Eigen::VectorXd(100.0 * w.raw / w.r_squared) : Eigen::VectorXd::Zero(p);
  return w;
}

RelativeWeights relative_weights_from_moments(const Eigen::MatrixXd& gram, const Eigen::VectorXd& sums, long rows) {
  const Eigen::Index p = gram.rows() - 1;
  if (rows < 2) throw std::invalid_argument("relative weights: need at least two rows");
  const double n = static_cast<double>(rows);
  const Eigen::VectorXd mean = sums / n;
  const Eigen::MatrixXd cov = (gram - n * mean * mean.transpose()) / (n - 1.0);
  // Columns with no variance (relative to their magnitude) drop out of the analysis.
  std::vector<Eigen::Index> live;
  for (Eigen::Index c = 0; c < p; ++c) {
    const double scale = gram(c, c) / n;
    if (cov(c, c) > 1e-12 * scale && cov(c, c) > 0) live.push_back(c);
  }
  if (!(cov(p, p) > 0)) throw std::invalid_argument("relative weights: the torques have no variance");
  const auto m = static_cast<Eigen::Index>(live.size());
  Eigen::MatrixXd rxx(m, m);
  Eigen::VectorXd rxy(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Index a = live[static_cast<std::size_t>(i)];
    rxy[i] = cov(a, p) / std::sqrt(cov(a, a) * cov(p, p));
    for (Eigen::Index j = 0; j < m; ++j) {
      const Eigen::Index b = live[static_cast<std::size_t>(j)];
      rxx(i, j) = i == j ? 1.0 : cov(a, b) / std::sqrt(cov(a, a) * cov(b, b));
    }
  }
  const RelativeWeights live_w = relative_weights(rxx, rxy);
  RelativeWeights w;
  w.raw = Eigen::VectorXd::Zero(p);
  w.percent = Eigen::VectorXd::Zero(p);
  for (Eigen::Index i = 0; i < m; ++i) {
    w.raw[live[static_cast<std::size_t>(i)]] = live_w.raw[i];
    w.percent[live[static_cast<std::size_t>(i)]] = live_w.percent[i];
  }
  w.r_squared = live_w.r_squared;
  return w;
}

}  // namespace tauguard::identification
