// Identification from a controller's M(q) and g(q) (eq. 2.14, 2.15): with the true model's
// M and g every base parameter is recovered; with a controller that uses a prototype in
// which some parameters are zero (as the thesis found for the LWR's FRI), those come out
// at zero with small t-statistics and the elimination removes them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "tauguard/identification/estimation/elimination.hpp"
#include "tauguard/identification/estimation/least_squares_fit.hpp"
#include "tauguard/identification/mass_gravity/mass_gravity_regression.hpp"
#include "tauguard/identification/model/robot_model.hpp"
#include "tauguard/identification/output/table_report.hpp"

namespace tauguard::identification {
namespace {

MassGravitySample sample_at(const RobotModel& robot, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MassGravitySample s;
  const auto n = static_cast<std::size_t>(robot.dof);
  s.q.resize(n);
  s.m.resize(n * n);
  s.g.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    s.q[j] = robot.position_min[j] + u(rng) * (robot.position_max[j] - robot.position_min[j]);
  }
  robot.mass_matrix(s.q.data(), s.m.data());
  robot.gravity(s.q.data(), s.g.data());
  return s;
}

TEST(IdentificationMassGravity, TrueMassMatrixAndGravityGiveEveryBaseParameter) {
  for (const char* name : {"lwr4", "puma560"}) {
    const RobotModel& robot = robot_model(name);
    std::mt19937_64 rng(21);
    RegressionAccumulator acc = mass_gravity_accumulator(robot);
    for (int k = 0; k < 60; ++k) add_mass_gravity_sample(robot, sample_at(robot, rng), acc);
    const LeastSquaresFit fit = fit_least_squares(acc, robot.base_names);
    for (int c = 0; c < robot.base_parameters; ++c) {
      EXPECT_NEAR(fit.estimate[c], robot.base_values[static_cast<std::size_t>(c)], 1e-9) << name << " " << robot.base_names[c];
    }
    EXPECT_LT(std::sqrt(fit.residual_variance), 1e-10) << name;
    // Y_g and the Y_Mi: gravity's parameters come from Y_g; ZZ1R only from Y_M1.
    const auto terms = contributing_terms(acc.joint_energy());
    EXPECT_EQ(terms[0], "Y_M1") << name;
  }
}

TEST(IdentificationMassGravity, PrototypeParametersSetToZeroAreFoundAndEliminated) {
  // The controller's prototype: the LWR's shipped parameters, in which the rotor inertias
  // IA3..IA6 and most of link 7's are exactly zero (as the thesis's Table 2.7 found in the
  // FRI's M and g), with M and g rounded to float (FRI sends 32-bit floats).
  const RobotModel& truth = robot_model("lwr4");
  const auto index = [&](const std::string& n) {
    return static_cast<int>(std::find(truth.base_names.begin(), truth.base_names.end(), n) - truth.base_names.begin());
  };
  const int xx4 = index("XX4R");
  ASSERT_LT(xx4, truth.base_parameters);
  std::mt19937_64 rng(4);
  RegressionAccumulator acc = mass_gravity_accumulator(truth);
  for (int k = 0; k < 200; ++k) {
    MassGravitySample s = sample_at(truth, rng);
    // Float rounding of what the controller sends.
    for (auto& v : s.m) v = static_cast<double>(static_cast<float>(v));
    for (auto& v : s.g) v = static_cast<double>(static_cast<float>(v));
    add_mass_gravity_sample(truth, s, acc);
  }
  const LeastSquaresFit fit = fit_least_squares(acc, truth.base_names);
  // Parameters that the shipped model has at exactly zero come out near zero with a |t|
  // that is small next to the others' (the float rounding is not independent noise, so
  // the t of a zero parameter is not quite N(0, 1)); the large ones have huge |t|.
  int zeros = 0;
  for (int c = 0; c < truth.base_parameters; ++c) {
    const double v = truth.base_values[static_cast<std::size_t>(c)];
    EXPECT_LT(std::abs(fit.estimate[c] - v), 15.0 * fit.standard_error[c]) << truth.base_names[c];
    if (v == 0.0) {
      ++zeros;
      EXPECT_LT(std::abs(fit.t_statistic[c]), 15.0) << truth.base_names[c];
    }
  }
  ASSERT_GT(zeros, 0);
  EXPECT_GT(std::abs(fit.t_statistic[xx4]), 1e3);
  // The elimination with a t threshold of 20 removes the parameters that are zero and keeps
  // every one that is not tiny.
  EliminationOptions opt;
  opt.t_threshold = 20;
  std::vector<int> all(static_cast<std::size_t>(truth.base_parameters));
  std::iota(all.begin(), all.end(), 0);
  const EliminationResult r = eliminate(acc, all, truth.base_names, opt);
  for (int c = 0; c < truth.base_parameters; ++c) {
    const bool zero = truth.base_values[static_cast<std::size_t>(c)] == 0.0;
    const bool tiny = std::abs(truth.base_values[static_cast<std::size_t>(c)]) < 1e-6;
    if (zero) {
      EXPECT_FALSE(r.significant[static_cast<std::size_t>(c)]) << truth.base_names[c];
    }
    if (!tiny) {
      EXPECT_TRUE(r.significant[static_cast<std::size_t>(c)]) << truth.base_names[c];
    }
  }
  const std::string report = table_report(r, truth.base_names, contributing_terms(acc.joint_energy()), opt);
  EXPECT_NE(report.find("Y_g"), std::string::npos) << report;
}

}  // namespace
}  // namespace tauguard::identification
