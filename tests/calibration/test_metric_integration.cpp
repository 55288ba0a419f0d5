// EM[q] over whole trajectories (eq. 3.28): at rest against KDL, linear in the joint
// weights, halved by a time weight that zeroes half of a time-symmetric trajectory, the
// B_Theta term doubled by a doubled relative B_Theta, and the trapezoid rule converging.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/calibration/metric/estimation_metric.hpp"
#include "metric_reference.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"
#include "tauguard/formats/robot/model_band.hpp"
#include "support/random_arm.hpp"
#include "support/robots.hpp"

using namespace tauguard;

namespace {

// A via-point trajectory: one row of angles (rad) per joint, at times t.
std::unique_ptr<sim::Trajectory> via_points(const robot::RobotDescription& r, const std::vector<double>& t,
                                            const std::vector<std::vector<double>>& q_rad) {
  std::ostringstream y;
  y << "format: tauguard-trajectory-1\nkind: via_points\nvia_points:\n  t_s: [";
  for (std::size_t i = 0; i < t.size(); ++i) y << (i ? ", " : "") << t[i];
  y << "]\n  q_rad:\n";
  for (const auto& row : q_rad) {
    y << "    - [";
    for (std::size_t i = 0; i < row.size(); ++i) y << (i ? ", " : "") << row[i];
    y << "]\n";
  }
  return sim::load_trajectory_string(y.str(), "test_trajectory.yaml", r);
}

struct Lwr {
  robot::RobotDescription robot = test::shipped_robot("lwr4");
  dynamics::DerivedModel model = dynamics::derive(robot);
  robot::ModelBand band = robot::load_model_band(test::source_path("robots/lwr4_model_band.yaml"), robot,
                                                 model.base.independent.size());
};
const Lwr& lwr() {
  static const Lwr l;
  return l;
}

std::unique_ptr<sim::Trajectory> ch3(int k) {
  return sim::load_trajectory(
      test::source_path("host_sim/trajectories/ch3_lwr_trajectory" + std::to_string(k) + ".yaml"), lwr().robot);
}

calibration::MetricResult lwr_metric(const sim::Trajectory& tr, const calibration::MetricOptions& opt,
                                     const robot::ModelBand& band) {
  calibration::MetricIntegrand f(lwr().model, calibration::bounds_from_band(band, lwr().model));
  return calibration::estimation_metric(f, tr, opt);
}

calibration::MetricOptions with_step(double step) {
  calibration::MetricOptions o;
  o.step = step;
  return o;
}

}  // namespace

TEST(EstimationMetric, AtRestIsTheDurationTimesTheIntegrandFromKdl) {
  std::mt19937_64 rng(36);
  const auto r = test::random_arm(4, rng);
  const dynamics::DerivedModel model = dynamics::derive(r);
  std::vector<double> bq(model.piece_factors.size()), bt(model.base.independent.size());
  for (double& b : bq) b = std::uniform_real_distribution<double>(0.05, 0.5)(rng);
  for (double& b : bt) b = std::uniform_real_distribution<double>(0.01, 0.1)(rng);
  const Eigen::Vector4d q(0.3, -0.7, 1.1, 0.2);
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < 4; ++i) rows.push_back({q(i), q(i)});
  const auto tr = via_points(r, {0, 2.5}, rows);

  calibration::MetricIntegrand f(model, {bq, bt});
  calibration::MetricOptions opt;
  opt.joint_weights = Eigen::Vector4d(1.0, 2.0, 0.0, 0.5);
  const auto m = calibration::estimation_metric(f, *tr, opt);

  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(4);
  const Eigen::VectorXd a = test::reference_q_term(r, q, bq);
  const Eigen::VectorXd b =
      test::reference_theta_term(test::reference_base_regressor(r, model.base.independent, q, zero, zero), bt);
  EXPECT_NEAR(m.q_term, 2.5 * opt.joint_weights.dot(a), 1e-9 * m.q_term);
  EXPECT_NEAR(m.theta_term, 2.5 * opt.joint_weights.dot(b), 1e-9 * m.theta_term);
  EXPECT_DOUBLE_EQ(m.em, m.q_term + m.theta_term);
  EXPECT_EQ(m.q_term_joint(2), 0.0);  // weight 0
  EXPECT_EQ(m.steps, 2500u);
  EXPECT_GT(m.q_term, 0);
  EXPECT_GT(m.theta_term, 0);
}

TEST(EstimationMetric, IsLinearInTheJointWeights) {
  const auto tr = ch3(1);
  const auto& band = lwr().band;
  calibration::MetricOptions opt = with_step(0.005);
  const auto ones = lwr_metric(*tr, opt, band);
  const Eigen::VectorXd w = (Eigen::VectorXd(7) << 0.5, 2.0, 0.0, 1.5, 3.0, 0.25, 1.0).finished();
  opt.joint_weights = w;
  const auto weighted = lwr_metric(*tr, opt, band);
  // Each joint's share is its unweighted share times w_j; the total is their sum.
  double expected = 0;
  for (int j = 0; j < 7; ++j) {
    EXPECT_NEAR(weighted.q_term_joint(j), w(j) * ones.q_term_joint(j), 1e-12 * ones.q_term) << j;
    EXPECT_NEAR(weighted.theta_term_joint(j), w(j) * ones.theta_term_joint(j), 1e-12 * ones.theta_term) << j;
    expected += w(j) * (ones.q_term_joint(j) + ones.theta_term_joint(j));
  }
  EXPECT_NEAR(weighted.em, expected, 1e-12 * expected);
  opt.joint_weights = 2 * w;
  EXPECT_NEAR(lwr_metric(*tr, opt, band).em, 2 * weighted.em, 1e-12 * weighted.em);
  // A moving joint of the ch3 trajectories contributes; a joint weight of 0 removes one.
  EXPECT_GT(ones.q_term_joint(1), 0);
  EXPECT_EQ(weighted.q_term_joint(2) + weighted.theta_term_joint(2), 0.0);
}

TEST(EstimationMetric, ZeroingHalfOfATimeSymmetricTrajectoryHalvesIt) {
  // a -> b -> a in equal times: q(2 - t) = q(t), qd flips sign, qdd does not, so the
  // integrand (which sees qd only in products) is symmetric about t = 1.
  const std::vector<std::vector<double>> rows = {{-0.5, 0.4, -0.5}, {-0.3, 0.2, -0.3}, {0, 0, 0}, {-0.4, 0.6, -0.4},
                                                 {0, 0, 0},         {0, 0, 0},         {0, 0, 0}};
  const auto tr = via_points(lwr().robot, {0, 1, 2}, rows);
  const auto& band = lwr().band;
  const auto full = lwr_metric(*tr, with_step(1e-3), band);
  for (const calibration::TimeWeightInterval half : {calibration::TimeWeightInterval{1, 2, 0},
                                                     calibration::TimeWeightInterval{-1, 1, 0}}) {
    calibration::MetricOptions opt = with_step(1e-3);
    opt.time_weight.add(half);
    const auto m = lwr_metric(*tr, opt, band);
    EXPECT_NEAR(m.em, full.em / 2, 1e-9 * full.em) << half.t0;
    EXPECT_NEAR(m.q_term, full.q_term / 2, 1e-9 * full.q_term) << half.t0;
    EXPECT_NEAR(m.theta_term, full.theta_term / 2, 1e-9 * full.theta_term) << half.t0;
    EXPECT_EQ(m.steps, 1000u);  // the zero-weight half is not evaluated
  }
  // A weight of 3 on one half: (1 + 3) / 2 of the whole.
  calibration::MetricOptions opt = with_step(1e-3);
  opt.time_weight.add({1, 5, 3});
  EXPECT_NEAR(lwr_metric(*tr, opt, band).em, 2 * full.em, 1e-9 * full.em);
}

TEST(EstimationMetric, DoublingTheRelativeBThetaDoublesTheThetaTermOnly) {
  const auto tr = ch3(3);
  robot::ModelBand twice = lwr().band;
  twice.theta_relative *= 2;
  const auto a = lwr_metric(*tr, with_step(0.005), lwr().band);
  const auto b = lwr_metric(*tr, with_step(0.005), twice);
  EXPECT_NEAR(b.theta_term, 2 * a.theta_term, 1e-12 * a.theta_term);
  EXPECT_NEAR(b.q_term, a.q_term, 1e-12 * a.q_term);
  EXPECT_GT(a.theta_term, 0);
}

TEST(EstimationMetric, HeldJointsOnlyLowerTheBQTerm) {
  const auto tr = ch3(2);
  calibration::MetricBounds b = calibration::bounds_from_band(lwr().band, lwr().model);
  calibration::MetricIntegrand all(lwr().model, b);
  calibration::zero_rate_bounds(b, lwr().model.piece_factors, {2, 4, 5, 6});
  calibration::MetricIntegrand held(lwr().model, b);
  const auto opt = with_step(0.005);
  const auto m_all = calibration::estimation_metric(all, *tr, opt), m_held = calibration::estimation_metric(held, *tr, opt);
  EXPECT_LT(m_held.q_term, m_all.q_term);
  EXPECT_GT(m_held.q_term, 0.5 * m_all.q_term);  // joints 1, 2, 4's own accelerations dominate
  EXPECT_DOUBLE_EQ(m_held.theta_term, m_all.theta_term);
}

TEST(EstimationMetric, TheTrapezoidRuleConvergesAtSecondOrder) {
  const auto tr = ch3(3);
  const double e4 = lwr_metric(*tr, with_step(4e-3), lwr().band).em;
  const double e2 = lwr_metric(*tr, with_step(2e-3), lwr().band).em;
  const double e1 = lwr_metric(*tr, with_step(1e-3), lwr().band).em;
  // Differences shrink about fourfold per halving; at 1 ms the rule is far inside the
  // digits the comparison uses.
  EXPECT_LT(std::abs(e1 - e2), 0.5 * std::abs(e2 - e4) + 1e-12 * e1);
  EXPECT_LT(std::abs(e1 - e2), 1e-6 * e1);
}

TEST(EstimationMetric, StepsDivideEachPieceEvenly) {
  const auto tr = ch3(1);  // 7 s
  EXPECT_EQ(lwr_metric(*tr, with_step(1e-3), lwr().band).steps, 7000u);
  EXPECT_EQ(lwr_metric(*tr, with_step(0.3), lwr().band).steps, 24u);  // 7 / 24 <= 0.3 < 7 / 23
  calibration::MetricOptions opt = with_step(1e-3);
  opt.time_weight.add({2.0, 2.0005, 2});
  EXPECT_EQ(lwr_metric(*tr, opt, lwr().band).steps, 7001u);  // 2000 + 1 + 5000
}

TEST(EstimationMetric, BadOptionsAreRejected) {
  const auto tr = ch3(1);
  calibration::MetricOptions opt;
  opt.joint_weights = Eigen::VectorXd::Ones(6);
  EXPECT_THROW(lwr_metric(*tr, opt, lwr().band), std::invalid_argument);
  opt.joint_weights = -Eigen::VectorXd::Ones(7);
  EXPECT_THROW(lwr_metric(*tr, opt, lwr().band), std::invalid_argument);
  EXPECT_THROW(lwr_metric(*tr, with_step(0), lwr().band), std::invalid_argument);
  const auto puma = test::shipped_robot("puma560");
  const auto puma_tr = sim::load_trajectory(test::source_path("host_sim/trajectories/ch5_puma_table5_1.yaml"), puma);
  EXPECT_THROW(lwr_metric(*puma_tr, with_step(0.01), lwr().band), std::invalid_argument);
}
