#include "tauguard/identification/regression/accumulate_samples.hpp"

#include <cmath>
#include <vector>

namespace tauguard::identification {

long accumulate_samples(const RobotModel& robot, const ColumnLayout& layout, const Samples& s,
                        RegressionAccumulator& into, const RowSelection& selection) {
  long added = 0;
  const int p = layout.columns();
  const int n = s.dof;
  std::vector<double> rows(static_cast<std::size_t>(n * layout.columns()));
  if (layout.elasticity && s.tau_dot.size() != s.q.size()) {
    throw DataError(s.source + ": the elasticity columns need d/dt tau, which these samples do not have");
  }
  for (int k = 0; k < s.count(); ++k) {
    const std::size_t at = static_cast<std::size_t>(k * n);
    const std::pair<const char*, const std::vector<double>*> fields[] = {
        {"q", &s.q}, {"qd", &s.qd}, {"qdd", &s.qdd}, {"tau", &s.tau}, {"tau_dot", &s.tau_dot}};
    for (const auto& [name, v] : fields) {
      if (v == &s.tau_dot && !layout.elasticity) continue;
      for (int j = 0; j < n; ++j) {
        const double x = (*v)[at + static_cast<std::size_t>(j)];
        if (!std::isfinite(x)) {
          throw DataError(s.source + ": sample " + std::to_string(k) + " (t = " + std::to_string(s.t[static_cast<std::size_t>(k)]) +
                          " s): " + name + std::to_string(j + 1) + " = " + std::to_string(x) + " is not finite");
        }
      }
    }
    regressor_rows(robot, layout, s.q.data() + at, s.qd.data() + at, s.qdd.data() + at, rows.data(),
                   layout.elasticity ? s.tau_dot.data() + at : nullptr);
    for (int j = 0; j < n; ++j) {
      if (std::abs(s.qd[at + static_cast<std::size_t>(j)]) < selection.min_speed) continue;
      into.add_row(rows.data() + static_cast<std::ptrdiff_t>(j) * p, s.tau[at + static_cast<std::size_t>(j)], j);
      ++added;
    }
  }
  return added;
}

}  // namespace tauguard::identification
