#include "tauguard/identification/regression/column_layout.hpp"

#include <cmath>
#include <stdexcept>

namespace tauguard::identification {

namespace {
int per_joint(const ColumnLayout& l) { return (l.friction.coulomb ? 2 : 0) + (l.friction.viscous ? 1 : 0); }
}  // namespace

int ColumnLayout::coulomb_positive_column(int j) const {
  return friction.coulomb ? base + j * per_joint(*this) : -1;
}
int ColumnLayout::coulomb_negative_column(int j) const {
  return friction.coulomb ? base + j * per_joint(*this) + 1 : -1;
}
int ColumnLayout::viscous_column(int j) const {
  return friction.viscous ? base + j * per_joint(*this) + (friction.coulomb ? 2 : 0) : -1;
}
int ColumnLayout::elasticity_column(int j) const { return elasticity ? base + dof * per_joint(*this) + j : -1; }

int ColumnLayout::friction_joint(int column) const {
  const int k = per_joint(*this);
  if (column < base) return -1;
  if (column >= base + dof * k) return elasticity && column < base + dof * (k + 1) ? column - base - dof * k : -1;
  return (column - base) / k;
}

ColumnLayout make_layout(const RobotModel& robot, const FrictionColumns& friction, bool elasticity) {
  ColumnLayout l;
  l.dof = robot.dof;
  l.base = robot.base_parameters;
  l.friction = friction;
  l.elasticity = elasticity;
  l.names = robot.base_names;
  for (int j = 1; j <= robot.dof; ++j) {
    if (friction.coulomb) {
      l.names.push_back("Fc+" + std::to_string(j));
      l.names.push_back("Fc-" + std::to_string(j));
    }
    if (friction.viscous) l.names.push_back("Fv" + std::to_string(j));
  }
  if (elasticity) {
    for (int j = 1; j <= robot.dof; ++j) l.names.push_back("DK" + std::to_string(j));
  }
  return l;
}

void regressor_rows(const RobotModel& robot, const ColumnLayout& layout, const double* q, const double* qd,
                    const double* qdd, double* out, const double* tau_dot) {
  if (layout.elasticity && tau_dot == nullptr) {
    throw std::invalid_argument("regressor_rows: the elasticity columns need d/dt tau_J");
  }
  const int n = layout.dof, nb = layout.base, p = layout.columns();
  // Y_b is written compactly first, then spread to the wider rows from the last row back
  // (row r of Y_b never overlaps a later row's new place).
  robot.base_regressor(q, qd, qdd, out);
  for (int r = n - 1; r >= 0; --r) {
    for (int c = nb - 1; c >= 0; --c) out[r * p + c] = out[r * nb + c];
    for (int c = nb; c < p; ++c) out[r * p + c] = 0.0;
  }
  for (int j = 0; j < n; ++j) {
    double* row = out + j * p;
    if (layout.friction.coulomb) {
      // tau_f = C+ for qd > 0 and C- (a negative number, Table 2.2) for qd < 0: two
      // columns so that an asymmetric friction is not forced into one magnitude.
      if (qd[j] > layout.friction.velocity_deadband) row[layout.coulomb_positive_column(j)] = 1.0;
      if (qd[j] < -layout.friction.velocity_deadband) row[layout.coulomb_negative_column(j)] = 1.0;
    }
    if (layout.friction.viscous) row[layout.viscous_column(j)] = qd[j];
    if (layout.elasticity) row[layout.elasticity_column(j)] = -tau_dot[j];
  }
}

std::vector<double> shipped_parameters(const RobotModel& robot, const ColumnLayout& layout) {
  std::vector<double> theta(static_cast<std::size_t>(layout.columns()), 0.0);
  for (int i = 0; i < layout.base; ++i) theta[static_cast<std::size_t>(i)] = robot.base_values[static_cast<std::size_t>(i)];
  for (int j = 0; j < layout.dof; ++j) {
    const auto sj = static_cast<std::size_t>(j);
    if (layout.friction.coulomb) {
      theta[static_cast<std::size_t>(layout.coulomb_positive_column(j))] = robot.coulomb_positive[sj];
      theta[static_cast<std::size_t>(layout.coulomb_negative_column(j))] = robot.coulomb_negative[sj];
    }
    if (layout.friction.viscous) theta[static_cast<std::size_t>(layout.viscous_column(j))] = robot.viscous[sj];
  }
  return theta;
}

}  // namespace tauguard::identification
