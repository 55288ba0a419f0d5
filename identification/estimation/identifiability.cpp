#include "tauguard/identification/estimation/identifiability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "tauguard/calibration/fit/fits/decompositions.hpp"

namespace tauguard::identification {

std::string Identifiability::message() const {
  if (identifiable) return {};
  std::ostringstream o;
  o << "the data cannot identify every parameter (rank " << rank << ", condition number of the column-scaled regressor "
    << condition_number << ")";
  if (!unexcited.empty()) {
    o << "; never excited (zero column):";
    for (const auto& n : unexcited) o << ' ' << n;
  }
  for (const auto& w : weak) {
    o << "; unidentifiable combination (relative singular value " << w.relative_singular_value << "):";
    for (const auto& [name, c] : w.parameters) o << ' ' << name << " (" << c << ")";
  }
  o << ". Excite these parameters more (other trajectories or joints), or leave them out of the fit";
  return o.str();
}

Identifiability check_identifiability(const Eigen::MatrixXd& a, const std::vector<std::string>& names,
                                      const IdentifiabilityOptions& options) {
  Identifiability d;
  const Eigen::Index p = a.cols();
  Eigen::VectorXd norms = a.colwise().norm().transpose();
  const double max_norm = norms.size() ? norms.maxCoeff() : 0.0;
  Eigen::MatrixXd scaled = a;
  std::vector<Eigen::Index> live;
  for (Eigen::Index c = 0; c < p; ++c) {
    // A column this small relative to the largest carries no information in double.
    if (!(norms[c] > max_norm * 1e-13) || norms[c] == 0.0) {
      d.unexcited.push_back(names[static_cast<std::size_t>(c)]);
      scaled.col(c).setZero();
    } else {
      scaled.col(c) /= norms[c];
    }
  }
  const linalg::Svd svd = linalg::jacobi_svd(scaled, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singular_values;
  const double smax = s.size() ? s[0] : 0.0;
  d.rank = 0;
  for (Eigen::Index k = 0; k < s.size(); ++k) {
    if (s[k] > smax * options.min_relative_singular_value) ++d.rank;
  }
  d.condition_number = (s.size() && s[s.size() - 1] > 0) ? smax / s[s.size() - 1] : std::numeric_limits<double>::infinity();
  // Singular vectors of the weak directions, leaving out the zero columns (named already).
  for (Eigen::Index k = 0; k < p; ++k) {
    const double sk = k < s.size() ? s[k] : 0.0;
    if (sk > smax * options.min_relative_singular_value) continue;
    WeakDirection w;
    w.relative_singular_value = smax > 0 ? sk / smax : 0.0;
    const Eigen::VectorXd v = svd.v.col(k);
    bool only_unexcited = true;
    std::vector<std::pair<double, Eigen::Index>> order;
    for (Eigen::Index c = 0; c < p; ++c) {
      if (std::abs(v[c]) > options.component_share) {
        order.emplace_back(-std::abs(v[c]), c);
        if (scaled.col(c).squaredNorm() > 0) only_unexcited = false;
      }
    }
    if (only_unexcited) continue;
    std::sort(order.begin(), order.end());
    for (const auto& [neg, c] : order) {
      if (scaled.col(c).squaredNorm() > 0) w.parameters.emplace_back(names[static_cast<std::size_t>(c)], v[c]);
    }
    d.weak.push_back(std::move(w));
  }
  d.identifiable = d.unexcited.empty() && d.weak.empty() && a.rows() >= p;
  return d;
}

}  // namespace tauguard::identification
