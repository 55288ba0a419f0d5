// The estimation core on synthetic data with known truth: recovery, the covariance and
// t-statistics, Johnson's relative weights against an independent computation, the
// elimination, the segment meta-analysis and the diagnoses of data that cannot identify.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "tauguard/identification/estimation/elimination.hpp"
#include "tauguard/identification/estimation/least_squares_fit.hpp"
#include "tauguard/identification/estimation/meta_analysis.hpp"
#include "tauguard/identification/estimation/relative_weights.hpp"
#include "tauguard/calibration/fit/fits/decompositions.hpp"
#include "synthetic_data.hpp"
#include "tauguard/identification/model/robot_model.hpp"
#include "tauguard/identification/output/table_report.hpp"
#include "tauguard/identification/regression/column_layout.hpp"

namespace tauguard::identification {
namespace {

using testing::accumulate;
using testing::synthetic_data;
using testing::true_parameters;

double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

TEST(IdentificationCore, RecoversLwrBaseParametersAndFrictionWithinTheirStandardErrors) {
  const RobotModel& robot = robot_model("lwr4");
  const ColumnLayout layout = make_layout(robot, {});
  ASSERT_EQ(layout.columns(), 48 + 3 * 7);
  const Eigen::VectorXd theta = true_parameters(robot, layout);
  const double sigma = 0.05;
  const auto data = synthetic_data(robot, layout, theta, 1500, sigma, 11);
  RegressionAccumulator acc(layout.columns(), robot.dof);
  accumulate(data, acc);
  const LeastSquaresFit fit = fit_least_squares(acc, layout.names);

  // The estimate is the QR least-squares solution of the whole stacked data.
  const Eigen::VectorXd dense = linalg::qr_solve(data.w, data.y);
  EXPECT_LT(relative_difference(fit.estimate, dense), 1e-9);
  // Residual variance close to the noise's; every parameter within 5 standard errors.
  EXPECT_NEAR(fit.residual_variance / (sigma * sigma), 1.0, 0.06);
  for (int c = 0; c < layout.columns(); ++c) {
    EXPECT_LT(std::abs(fit.estimate[c] - theta[c]), 5.0 * fit.standard_error[c]) << layout.names[c];
    EXPECT_NEAR(fit.t_statistic[c], fit.estimate[c] / fit.standard_error[c], 1e-12 * std::abs(fit.t_statistic[c]));
  }
  // The covariance is the analytic sigma^2 (W^T W)^-1 (computed here from the dense W).
  const Eigen::MatrixXd analytic =
      fit.residual_variance * linalg::inverse(data.w.transpose() * data.w);
  EXPECT_LT(relative_difference(fit.covariance, analytic), 1e-6);
  const double rss = (data.w * dense - data.y).squaredNorm();
  EXPECT_NEAR(fit.residual_sum_of_squares, rss, 1e-9 * rss);
  // Well-excited friction columns are estimated to a few percent.
  EXPECT_NEAR(fit.estimate[layout.coulomb_positive_column(5)], robot.coulomb_positive[5], 0.02);
  EXPECT_NEAR(fit.estimate[layout.coulomb_negative_column(5)], robot.coulomb_negative[5], 0.02);
}

TEST(IdentificationCore, StandardizedErrorsOverRepeatsHaveUnitSpread) {
  // Coverage: (estimate - truth) / standard error over seeds is ~N(0, 1) per parameter.
  const RobotModel& robot = robot_model("puma560");
  const ColumnLayout layout = make_layout(robot, {});
  const Eigen::VectorXd theta = true_parameters(robot, layout);
  double sum = 0, sum2 = 0;
  int inside = 0, count = 0;
  for (unsigned seed = 1; seed <= 25; ++seed) {
    const auto data = synthetic_data(robot, layout, theta, 250, 0.5, seed);
    RegressionAccumulator acc(layout.columns(), robot.dof);
    accumulate(data, acc);
    const LeastSquaresFit fit = fit_least_squares(acc, layout.names);
    for (int c = 0; c < layout.columns(); ++c) {
      const double z = (fit.estimate[c] - theta[c]) / fit.standard_error[c];
      sum += z;
      sum2 += z * z;
      inside += std::abs(z) < 1.96 ? 1 : 0;
      ++count;
    }
  }
  const double mean = sum / count, sd = std::sqrt(sum2 / count - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.08);
  EXPECT_NEAR(sd, 1.0, 0.08);
  EXPECT_NEAR(static_cast<double>(inside) / count, 0.95, 0.02);
}

// Johnson's relative weights from their definition on data: Z = U V^T, the orthonormal
// matrix closest to the standardized X (SVD X = U S V^T); beta from y on Z; Lambda from X on
// Z; eps_j = sum_k Lambda_kj^2 beta_k^2.
Eigen::VectorXd relative_weights_by_definition(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  const auto standardize = [](Eigen::MatrixXd m) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      m.col(c).array() -= m.col(c).mean();
      m.col(c) /= m.col(c).norm();
    }
    return m;
  };
  const Eigen::MatrixXd xs = standardize(x);
  const Eigen::VectorXd ys = standardize(y);
  const linalg::Svd svd = linalg::jacobi_svd(xs, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::MatrixXd z = svd.u * svd.v.transpose();
  const Eigen::VectorXd beta = z.transpose() * ys;    // y on the orthonormal Z
  const Eigen::MatrixXd lambda = z.transpose() * xs;  // X on Z (columns: X's)
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(x.cols());
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    for (Eigen::Index k = 0; k < x.cols(); ++k) eps[j] += lambda(k, j) * lambda(k, j) * beta[k] * beta[k];
  }
  return eps;
}

TEST(IdentificationCore, RelativeWeightsMatchTheirDefinitionOnThreeCorrelatedRegressors) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  const int rows = 400;
  Eigen::MatrixXd x(rows, 3);
  Eigen::VectorXd y(rows);
  for (int r = 0; r < rows; ++r) {
    const double a = g(rng), b = g(rng), c = g(rng);
    x(r, 0) = a + 3.0;
    x(r, 1) = 0.8 * a + 0.6 * b;  // correlated with column 0
    x(r, 2) = 0.3 * b + c - 1.0;
    y[r] = 2.0 * x(r, 0) - 1.0 * x(r, 1) + 0.5 * x(r, 2) + 0.7 * g(rng);
  }
  RegressionAccumulator acc(3, 1);
  for (int r = 0; r < rows; ++r) {
    const Eigen::Vector3d row = x.row(r).transpose();
    acc.add_row(row.data(), y[r], 0);
  }
  const Eigen::MatrixXd& tri = acc.triangle();
  Eigen::VectorXd sums(4);
  sums << acc.column_sums(), acc.y_sum();
  const RelativeWeights w = relative_weights_from_moments(tri.transpose() * tri, sums, acc.rows());
  const Eigen::VectorXd expected = relative_weights_by_definition(x, y);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(w.raw[j], expected[j], 1e-10) << j;
  // They partition R^2 of the regression with an intercept.
  Eigen::MatrixXd x1(rows, 4);
  x1 << x, Eigen::VectorXd::Ones(rows);
  const Eigen::VectorXd b = linalg::qr_solve(x1, y);
  const double r2 = 1.0 - (x1 * b - y).squaredNorm() / (y.array() - y.mean()).square().sum();
  EXPECT_NEAR(w.r_squared, r2, 1e-10);
  EXPECT_NEAR(w.percent.sum(), 100.0, 1e-9);
}

TEST(IdentificationCore, RelativeWeightsOfUncorrelatedRegressorsAreTheirSquaredCorrelations) {
  // By hand: with R_xx = I, Lambda = I and beta = r_xy, so eps_j = r_jy^2.
  const Eigen::MatrixXd rxx = Eigen::MatrixXd::Identity(3, 3);
  Eigen::Vector3d rxy(0.6, -0.3, 0.1);
  const RelativeWeights w = relative_weights(rxx, rxy);
  EXPECT_NEAR(w.raw[0], 0.36, 1e-14);
  EXPECT_NEAR(w.raw[1], 0.09, 1e-14);
  EXPECT_NEAR(w.raw[2], 0.01, 1e-14);
  EXPECT_NEAR(w.r_squared, 0.46, 1e-14);
  EXPECT_NEAR(w.percent[0], 100.0 * 0.36 / 0.46, 1e-12);
  // Two predictors with correlation r, each correlated r_y with y: by symmetry they split
  // R^2 = 2 r_y^2 / (1 + r) equally.
  Eigen::Matrix2d r2;
  r2 << 1.0, 0.5, 0.5, 1.0;
  const RelativeWeights s = relative_weights(r2, Eigen::Vector2d(0.6, 0.6));
  EXPECT_NEAR(s.raw[0], 0.24, 1e-14);
  EXPECT_NEAR(s.raw[1], 0.24, 1e-14);
}

TEST(IdentificationCore, EliminationDropsWeakInsignificantColumnsAndRefitsTheRest) {
  // Five regressors; columns 1 and 3 have true coefficient 0 and a tiny spread.
  std::mt19937_64 rng(8);
  std::normal_distribution<double> g(0.0, 1.0);
  const int rows = 3000;
  Eigen::MatrixXd x(rows, 5);
  Eigen::VectorXd y(rows);
  for (int r = 0; r < rows; ++r) {
    x(r, 0) = g(rng);
    x(r, 1) = 0.01 * g(rng);
    x(r, 2) = g(rng) + 0.3 * x(r, 0);
    x(r, 3) = 0.01 * g(rng);
    x(r, 4) = 1.0 + 0.5 * g(rng);
    y[r] = 3.0 * x(r, 0) - 2.0 * x(r, 2) + 1.5 * x(r, 4) + 0.1 * g(rng);
  }
  RegressionAccumulator acc(5, 1);
  for (int r = 0; r < rows; ++r) {
    const Eigen::VectorXd row = x.row(r).transpose();
    acc.add_row(row.data(), y[r], 0);
  }
  const std::vector<std::string> names{"a", "b", "c", "d", "e"};
  EliminationOptions opt;
  opt.t_threshold = 10.0;
  opt.weight_threshold_percent = 0.5;
  const EliminationResult res = eliminate(acc, {0, 1, 2, 3, 4}, names, opt);
  ASSERT_EQ(res.iterations.size(), 2u);
  EXPECT_EQ(res.eliminated_in, (std::vector<int>{0, 1, 0, 1, 0}));
  EXPECT_EQ(res.final_estimate[1], 0.0);
  EXPECT_EQ(res.final_estimate[3], 0.0);
  // The final estimate is the least-squares fit on the kept columns alone.
  Eigen::MatrixXd kept(rows, 3);
  kept << x.col(0), x.col(2), x.col(4);
  const Eigen::VectorXd b = linalg::qr_solve(kept, y);
  EXPECT_NEAR(res.final_estimate[0], b[0], 1e-10);
  EXPECT_NEAR(res.final_estimate[2], b[1], 1e-10);
  EXPECT_NEAR(res.final_estimate[4], b[2], 1e-10);
  // Iteration 1's marks are what the thresholds say of its t and weights.
  const auto& it1 = res.iterations[0];
  for (int c = 0; c < 5; ++c) {
    EXPECT_EQ(insignificant(it1.t_statistic[c], it1.weights.percent[c], opt), c == 1 || c == 3) << c;
  }
  // A column kept on purpose survives.
  EliminationOptions keep = opt;
  keep.keep = {3};
  EXPECT_EQ(eliminate(acc, {0, 1, 2, 3, 4}, names, keep).eliminated_in, (std::vector<int>{0, 1, 0, 0, 0}));
  // The report lists every parameter with its marks and final estimate.
  const std::string report = table_report(res, names, contributing_joints(acc.joint_energy()), opt);
  EXPECT_NE(report.find("iteration 2: 3 parameters"), std::string::npos) << report;
  EXPECT_NE(report.find("| J1"), std::string::npos) << report;
}

TEST(IdentificationCore, SegmentMetaAnalysisEqualsOneRegressionOnAllData) {
  const RobotModel& robot = robot_model("lwr4");
  const ColumnLayout layout = make_layout(robot, {});
  const Eigen::VectorXd theta = true_parameters(robot, layout);
  const auto data = synthetic_data(robot, layout, theta, 1200, 0.05, 3);
  RegressionAccumulator whole(layout.columns(), robot.dof);
  accumulate(data, whole);
  const LeastSquaresFit one = fit_least_squares(whole, layout.names);

  std::vector<RegressionAccumulator> segments;
  const Eigen::Index per = data.w.rows() / 4;
  for (int s = 0; s < 4; ++s) {
    segments.emplace_back(layout.columns(), robot.dof);
    accumulate(data, segments.back(), s * per, s == 3 ? data.w.rows() - 3 * per : per);
  }
  const SegmentFits meta = meta_analysis(segments, layout.names);
  ASSERT_EQ(meta.segments.size(), 4u);
  for (const auto& e : meta.segment_errors) EXPECT_TRUE(e.empty()) << e;
  // Segments differ from each other and from the whole ...
  EXPECT_GT(relative_difference(meta.segments[0].estimate, one.estimate), 1e-6);
  // ... but combine to it, to rounding: estimate, covariance, t, relative weights.
  EXPECT_LT(relative_difference(meta.combined.estimate, one.estimate), 1e-9);
  EXPECT_LT(relative_difference(meta.combined.covariance, one.covariance), 1e-8);
  EXPECT_LT(relative_difference(meta.combined.t_statistic, one.t_statistic), 1e-8);
  EXPECT_LT(relative_difference(meta.combined.weights.raw, one.weights.raw), 1e-8);
  EXPECT_NEAR(meta.combined.residual_sum_of_squares, one.residual_sum_of_squares, 1e-9 * one.residual_sum_of_squares);
  // The fixed-effect combination of the segments' fits alone gives the same.
  const CombinedEstimate c = combine_segment_fits(meta.segments);
  EXPECT_LT(relative_difference(c.estimate, one.estimate), 1e-7);
  EXPECT_LT(relative_difference(c.covariance, one.covariance), 1e-6);
  EXPECT_NEAR(c.residual_sum_of_squares, one.residual_sum_of_squares, 1e-6 * one.residual_sum_of_squares);
}

TEST(IdentificationCore, UnexcitedAndCollinearColumnsAreNamedNotEstimated) {
  const RobotModel& robot = robot_model("puma560");
  const ColumnLayout layout = make_layout(robot, {});
  const Eigen::VectorXd theta = true_parameters(robot, layout);
  auto data = synthetic_data(robot, layout, theta, 300, 0.1, 4);
  // Joint 3 never moves backwards: its C- column is zero.
  const int cneg3 = layout.coulomb_negative_column(2);
  data.w.col(cneg3).setZero();
  RegressionAccumulator acc(layout.columns(), robot.dof);
  accumulate(data, acc);
  try {
    fit_least_squares(acc, layout.names);
    FAIL() << "no diagnosis";
  } catch (const IdentifiabilityError& e) {
    EXPECT_EQ(e.diagnosis.unexcited, std::vector<std::string>{"Fc-3"});
    EXPECT_NE(std::string(e.what()).find("Fc-3"), std::string::npos) << e.what();
  }
  // Joint 6's viscous column a copy of its C+ column: the pair is named as one combination.
  auto dup = synthetic_data(robot, layout, theta, 300, 0.1, 4);
  dup.w.col(layout.viscous_column(5)) = 2.0 * dup.w.col(layout.coulomb_positive_column(5));
  RegressionAccumulator acc2(layout.columns(), robot.dof);
  accumulate(dup, acc2);
  try {
    fit_least_squares(acc2, layout.names);
    FAIL() << "no diagnosis";
  } catch (const IdentifiabilityError& e) {
    ASSERT_EQ(e.diagnosis.weak.size(), 1u) << e.what();
    const auto& params = e.diagnosis.weak[0].parameters;
    ASSERT_EQ(params.size(), 2u) << e.what();
    EXPECT_EQ(params[0].first == "Fc+6" ? params[1].first : params[0].first, "Fv6");
    EXPECT_NEAR(std::abs(params[0].second), std::sqrt(0.5), 1e-6);
  }
  // Fewer equations than parameters.
  RegressionAccumulator few(layout.columns(), robot.dof);
  accumulate(data, few, 0, 30);
  EXPECT_THROW(fit_least_squares(few, layout.names), std::invalid_argument);
}

TEST(IdentificationCore, StaticDataCannotSeparateInertiaAndSaysWhich) {
  // Samples at rest (qd = qdd = 0): only gravity's parameters are identifiable; the
  // diagnosis names the inertia parameters, the friction columns, and no gravity one.
  const RobotModel& robot = robot_model("puma560");
  const ColumnLayout layout = make_layout(robot, {false, false, 1e-3});
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RegressionAccumulator acc(layout.columns(), robot.dof);
  std::vector<double> q(6), zero(6, 0.0), rows(static_cast<std::size_t>(6 * layout.columns())), tau(6);
  for (int k = 0; k < 200; ++k) {
    for (int j = 0; j < 6; ++j) q[j] = u(rng);
    regressor_rows(robot, layout, q.data(), zero.data(), zero.data(), rows.data());
    robot.gravity(q.data(), tau.data());
    acc.add_sample(rows.data(), tau.data());
  }
  try {
    fit_least_squares(acc, layout.names);
    FAIL() << "no diagnosis";
  } catch (const IdentifiabilityError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("never excited (zero column): IA1R XX2R"), std::string::npos) << m;
    // Gravity's parameters (first moments) are not among the unidentifiable ones.
    for (const auto& name : e.diagnosis.unexcited) EXPECT_NE(name.substr(0, 1), "M") << name;
    for (const auto& w : e.diagnosis.weak) {
      for (const auto& [name, c] : w.parameters) EXPECT_NE(name.substr(0, 1), "M") << name;
    }
  }
}

}  // namespace
}  // namespace tauguard::identification
