// The integrand of EM[q] (eq. 3.28) from the derived model's regressor pieces, against the
// same sums built from KDL (metric_reference), for a random arm and the shipped robots; and
// the bounds it takes from a band file.
#include <gtest/gtest.h>

#include <random>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/calibration/metric/metric_integrand.hpp"
#include "metric_reference.hpp"
#include "tauguard/formats/robot/model_band.hpp"
#include "support/random_arm.hpp"
#include "support/robots.hpp"

using namespace tauguard;

namespace {

struct State {
  Eigen::VectorXd q, qd, qdd;
};

State random_state(const robot::RobotDescription& r, std::mt19937_64& rng) {
  const int n = r.dof();
  State s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    const auto& l = r.joints[static_cast<std::size_t>(i)].limits;
    s.q(i) = std::uniform_real_distribution<double>(l.position_min, l.position_max)(rng);
    s.qd(i) = std::uniform_real_distribution<double>(-l.velocity, l.velocity)(rng);
    s.qdd(i) = std::uniform_real_distribution<double>(-l.acceleration, l.acceleration)(rng);
  }
  return s;
}

std::vector<double> random_bounds(std::size_t size, std::mt19937_64& rng) {
  std::vector<double> b(size);
  for (double& x : b) x = std::uniform_real_distribution<double>(0.1, 1.0)(rng);
  return b;
}

// |a - b| <= tol * max(1, |b|) entry by entry.
void expect_near(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double tol, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a(i), b(i), tol * std::max(1.0, std::abs(b(i)))) << what << ", joint " << i + 1;
  }
}

void check_against_kdl(const robot::RobotDescription& r, std::mt19937_64& rng, int states) {
  const dynamics::DerivedModel model = dynamics::derive(r);
  const std::size_t l = model.piece_factors.size(), nb = model.base.independent.size();
  // Every component of Q bounded, the constant too, so that the gravity piece is checked as well.
  const std::vector<double> bq = random_bounds(l, rng), bt = random_bounds(nb, rng);
  calibration::MetricIntegrand f(model, {bq, bt});
  for (int s = 0; s < states; ++s) {
    const State x = random_state(r, rng);
    const auto terms = f(x.q, x.qd, x.qdd);
    expect_near(terms.q_term, test::reference_q_term(r, x.q, bq), 1e-9, r.name + " B_Q term");
    const Eigen::MatrixXd Y = test::reference_base_regressor(r, model.base.independent, x.q, x.qd, x.qdd);
    expect_near(terms.theta_term, test::reference_theta_term(Y, bt), 1e-9, r.name + " B_Theta term");
  }
}

}  // namespace

TEST(MetricIntegrand, BothTermsMatchKdlOnRandomArms) {
  std::mt19937_64 rng(6028);
  for (int dof : {2, 4, 6}) check_against_kdl(test::random_arm(dof, rng), rng, 4);
}

TEST(MetricIntegrand, BothTermsMatchKdlOnTheLwr) {
  std::mt19937_64 rng(28);
  check_against_kdl(test::shipped_robot("lwr4"), rng, 3);
}

TEST(MetricIntegrand, TermsAreLinearInTheirBounds) {
  std::mt19937_64 rng(5);
  const auto r = test::random_arm(3, rng);
  const dynamics::DerivedModel model = dynamics::derive(r);
  const auto bq = random_bounds(model.piece_factors.size(), rng), bt = random_bounds(model.base.independent.size(), rng);
  auto twice = [](std::vector<double> v) {
    for (double& x : v) x *= 2;
    return v;
  };
  const State x = random_state(r, rng);
  calibration::MetricIntegrand f(model, {bq, bt}), fq(model, {twice(bq), bt}), ft(model, {bq, twice(bt)});
  const auto a = f(x.q, x.qd, x.qdd), b = fq(x.q, x.qd, x.qdd), c = ft(x.q, x.qd, x.qdd);
  expect_near(b.q_term, 2 * a.q_term, 1e-14, "B_Q doubled");
  expect_near(b.theta_term, a.theta_term, 1e-14, "B_Q doubled, Theta term");
  expect_near(c.theta_term, 2 * a.theta_term, 1e-14, "B_Theta doubled");
  expect_near(c.q_term, a.q_term, 1e-14, "B_Theta doubled, Q term");
  EXPECT_GT(a.q_term.minCoeff(), 0.0);
  EXPECT_GT(a.theta_term.minCoeff(), 0.0);
}

TEST(MetricIntegrand, BoundsOfTheWrongSizeOrSignAreRejected) {
  std::mt19937_64 rng(9);
  const auto r = test::random_arm(2, rng);
  const dynamics::DerivedModel model = dynamics::derive(r);
  const std::size_t l = model.piece_factors.size(), nb = model.base.independent.size();
  EXPECT_THROW(calibration::MetricIntegrand(model, {std::vector<double>(l - 1, 0.1), std::vector<double>(nb, 0.1)}),
               std::invalid_argument);
  EXPECT_THROW(calibration::MetricIntegrand(model, {std::vector<double>(l, 0.1), std::vector<double>(nb + 1, 0.1)}),
               std::invalid_argument);
  std::vector<double> negative(l, 0.1);
  negative[1] = -0.1;
  EXPECT_THROW(calibration::MetricIntegrand(model, {negative, std::vector<double>(nb, 0.1)}), std::invalid_argument);
  calibration::MetricIntegrand f(model, {std::vector<double>(l, 0.1), std::vector<double>(nb, 0.1)});
  EXPECT_THROW(f(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST(MetricIntegrand, HeldJointsLoseTheBoundsOfTheirRates) {
  // n = 3: Q = [qdd1 qdd2 qdd3 | qd1qd2 qd1qd3 qd2qd3 | qd1^2 qd2^2 qd3^2 | 1].
  const auto factors = dynamics::piece_factors(3);
  calibration::MetricBounds b{std::vector<double>(10, 1.0), {}};
  b.b_q.back() = 0;
  calibration::zero_rate_bounds(b, factors, {1});  // joint 2
  EXPECT_EQ(b.b_q, (std::vector<double>{1, 0, 1, 0, 1, 0, 1, 0, 1, 0}));
  calibration::zero_rate_bounds(b, factors, {0, 2});
  EXPECT_EQ(b.b_q, std::vector<double>(10, 0.0));
}

TEST(MetricIntegrand, TheLwrBandGivesTableThreePointOneAndTwoPercent) {
  const auto r = test::shipped_robot("lwr4");
  const dynamics::DerivedModel model = dynamics::derive(r);
  const auto band = robot::load_model_band(test::source_path("robots/lwr4_model_band.yaml"), r,
                                           model.base.independent.size());
  const auto b = calibration::bounds_from_band(band, model);
  ASSERT_EQ(b.b_q.size(), 36u);
  EXPECT_EQ(b.b_q[0], 0.37725);   // qdd of joint 1, Table 3.1
  EXPECT_EQ(b.b_q[7], 4.818e-5);  // qd1 qd2
  EXPECT_EQ(b.b_q[35], 0.0);      // the constant 1 is exact
  ASSERT_EQ(b.b_theta.size(), model.base.independent.size());
  for (std::size_t p = 0; p < b.b_theta.size(); ++p) {
    EXPECT_DOUBLE_EQ(b.b_theta[p], 0.02 * std::abs(model.base.values(static_cast<Eigen::Index>(p)))) << p;
  }
}
