#include "tauguard/identification/data/differentiation.hpp"

#include <stdexcept>
#include <string>

namespace tauguard::identification {

Derivatives central_differences(const std::vector<double>& q, double period_s) {
  if (q.size() < 3) throw std::invalid_argument("differentiation: a record of " + std::to_string(q.size()) + " samples");
  if (!(period_s > 0)) throw std::invalid_argument("differentiation: period " + std::to_string(period_s) + " s");
  Derivatives d;
  d.qd.reserve(q.size() - 2);
  d.qdd.reserve(q.size() - 2);
  for (std::size_t k = 1; k + 1 < q.size(); ++k) {
    d.qd.push_back((q[k + 1] - q[k - 1]) / (2.0 * period_s));
    d.qdd.push_back((q[k + 1] - 2.0 * q[k] + q[k - 1]) / (period_s * period_s));
  }
  return d;
}

}  // namespace tauguard::identification
