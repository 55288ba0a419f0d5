#include "tauguard/calibration/band/q_errors.hpp"

#include <cmath>
#include <stdexcept>

namespace tauguard::calibration::band {
namespace {

void keep(ComponentMax& m, double err, double t, int trajectory) {
  const double a = std::abs(err);
  // NaN never compares greater: an estimator that produced one must not pass silently.
  if (std::isnan(a)) throw std::runtime_error("the estimate is NaN at t = " + std::to_string(t) + " s");
  if (a > m.value || m.trajectory < 0) m = {a, t, trajectory};
}

void keep_larger(ComponentMax& m, const ComponentMax& o) {
  if (o.trajectory >= 0 && (m.trajectory < 0 || o.value > m.value)) m = o;
}

}  // namespace

int pair_index(int i, int j, int n) {
  // Pairs before row i: (n-1) + (n-2) + ... + (n-i) = i n - i (i + 1) / 2.
  return i * n - i * (i + 1) / 2 + (j - i - 1);
}

QErrorBounds::QErrorBounds(int dof)
    : n(dof),
      qdd(static_cast<std::size_t>(dof)),
      qd_products(static_cast<std::size_t>(dof * (dof - 1) / 2)),
      qd_squares(static_cast<std::size_t>(dof)),
      qd(static_cast<std::size_t>(dof)) {}

void QErrorBounds::add(const double* qd_hat, const double* qdd_hat, const double* qd_true, const double* qdd_true,
                       double t, int trajectory) {
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    keep(qdd[ui], qdd_hat[i] - qdd_true[i], t, trajectory);
    keep(qd[ui], qd_hat[i] - qd_true[i], t, trajectory);
    keep(qd_squares[ui], qd_hat[i] * qd_hat[i] - qd_true[i] * qd_true[i], t, trajectory);
    for (int j = i + 1; j < n; ++j) {
      keep(qd_products[static_cast<std::size_t>(pair_index(i, j, n))],
           qd_hat[i] * qd_hat[j] - qd_true[i] * qd_true[j], t, trajectory);
    }
  }
}

void QErrorBounds::merge(const QErrorBounds& o) {
  if (o.n != n) throw std::invalid_argument("merging Q error bounds of " + std::to_string(o.n) + " and " +
                                            std::to_string(n) + " joints");
  for (std::size_t k = 0; k < qdd.size(); ++k) keep_larger(qdd[k], o.qdd[k]);
  for (std::size_t k = 0; k < qd.size(); ++k) keep_larger(qd[k], o.qd[k]);
  for (std::size_t k = 0; k < qd_squares.size(); ++k) keep_larger(qd_squares[k], o.qd_squares[k]);
  for (std::size_t k = 0; k < qd_products.size(); ++k) keep_larger(qd_products[k], o.qd_products[k]);
}

}  // namespace tauguard::calibration::band
