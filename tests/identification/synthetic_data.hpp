// Synthetic identification data for the tests: random states inside the robot's limits,
// torques from the true model (Y_b theta_b plus the friction columns times the shipped
// friction) and Gaussian noise of a given sigma from a fixed seed.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Dense>

#include "tauguard/identification/model/robot_model.hpp"
#include "tauguard/identification/regression/column_layout.hpp"
#include "tauguard/identification/regression/regression_accumulator.hpp"

namespace tauguard::identification::testing {

struct SyntheticData {
  Eigen::MatrixXd w;  // stacked regressor, (samples * dof) x columns
  Eigen::VectorXd y;  // stacked torques
  std::vector<int> joint_of_row;
};

inline SyntheticData synthetic_data(const RobotModel& robot, const ColumnLayout& layout, const Eigen::VectorXd& theta,
                                    int samples, double sigma, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, sigma);
  const int n = robot.dof, p = layout.columns();
  SyntheticData d;
  d.w.resize(static_cast<Eigen::Index>(samples) * n, p);
  d.y.resize(static_cast<Eigen::Index>(samples) * n);
  std::vector<double> q(n), qd(n), qdd(n), rows(static_cast<std::size_t>(n * p));
  for (int k = 0; k < samples; ++k) {
    for (int j = 0; j < n; ++j) {
      const double mid = 0.5 * (robot.position_min[j] + robot.position_max[j]);
      const double half = 0.5 * (robot.position_max[j] - robot.position_min[j]);
      q[j] = mid + 0.9 * half * u(rng);
      qd[j] = 0.8 * robot.velocity_limit[j] * u(rng);
      qdd[j] = 0.8 * robot.acceleration_limit[j] * u(rng);
    }
    regressor_rows(robot, layout, q.data(), qd.data(), qdd.data(), rows.data());
    for (int j = 0; j < n; ++j) {
      const Eigen::Index r = static_cast<Eigen::Index>(k) * n + j;
      for (int c = 0; c < p; ++c) d.w(r, c) = rows[static_cast<std::size_t>(j * p + c)];
      d.y[r] = d.w.row(r).dot(theta) + noise(rng);
      d.joint_of_row.push_back(j);
    }
  }
  return d;
}

inline void accumulate(const SyntheticData& d, RegressionAccumulator& acc, Eigen::Index first = 0, Eigen::Index count = -1) {
  if (count < 0) count = d.w.rows() - first;
  Eigen::VectorXd row(d.w.cols());
  for (Eigen::Index r = first; r < first + count; ++r) {
    row = d.w.row(r).transpose();
    acc.add_row(row.data(), d.y[r], d.joint_of_row[static_cast<std::size_t>(r)]);
  }
}

inline Eigen::VectorXd true_parameters(const RobotModel& robot, const ColumnLayout& layout) {
  const std::vector<double> t = shipped_parameters(robot, layout);
  return Eigen::Map<const Eigen::VectorXd>(t.data(), static_cast<Eigen::Index>(t.size()));
}

}  // namespace tauguard::identification::testing
