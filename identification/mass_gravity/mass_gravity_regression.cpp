#include "tauguard/identification/mass_gravity/mass_gravity_regression.hpp"

#include <stdexcept>

namespace tauguard::identification {

RegressionAccumulator mass_gravity_accumulator(const RobotModel& robot) {
  return RegressionAccumulator(robot.base_parameters, robot.dof + 1);
}

void add_mass_gravity_sample(const RobotModel& robot, const MassGravitySample& s, RegressionAccumulator& into) {
  const int n = robot.dof, nb = robot.base_parameters;
  const auto un = static_cast<std::size_t>(n);
  if (s.q.size() != un || s.m.size() != un * un || s.g.size() != un) {
    throw std::invalid_argument("mass-matrix regression: a sample's q, M or g has the wrong size for " + robot.name);
  }
  std::vector<double> zero(un, 0.0), e(un, 0.0), yg(un * static_cast<std::size_t>(nb)), ym(yg.size()), row(static_cast<std::size_t>(nb));
  robot.base_regressor(s.q.data(), zero.data(), zero.data(), yg.data());
  for (int j = 0; j < n; ++j) into.add_row(yg.data() + static_cast<std::ptrdiff_t>(j) * nb, s.g[static_cast<std::size_t>(j)], n);
  for (int i = 0; i < n; ++i) {
    e.assign(un, 0.0);
    e[static_cast<std::size_t>(i)] = 1.0;
    robot.base_regressor(s.q.data(), zero.data(), e.data(), ym.data());
    for (int j = 0; j < n; ++j) {
      for (int c = 0; c < nb; ++c) {
        const std::size_t at = static_cast<std::size_t>(j * nb + c);
        row[static_cast<std::size_t>(c)] = ym[at] - yg[at];
      }
      into.add_row(row.data(), s.m[static_cast<std::size_t>(j * n + i)], i);
    }
  }
}

std::vector<std::string> contributing_terms(const Eigen::MatrixXd& term_energy, double share) {
  const Eigen::Index n = term_energy.rows() - 1;
  std::vector<std::string> out;
  for (Eigen::Index c = 0; c < term_energy.cols(); ++c) {
    const double total = term_energy.col(c).sum();
    std::string ms, s;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (total > 0 && term_energy(i, c) > share * total) ms += (ms.empty() ? "Y_M" : ",") + std::to_string(i + 1);
    }
    s = ms;
    if (total > 0 && term_energy(n, c) > share * total) s += (s.empty() ? "" : " ") + std::string("Y_g");
    out.push_back(s.empty() ? "-" : s);
  }
  return out;
}

}  // namespace tauguard::identification
