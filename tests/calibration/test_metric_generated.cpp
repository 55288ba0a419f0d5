// EM[q] of the LWR against the compiled generated model (<build>/generated/robots/lwr4): its
// base_regressor and constants, a path that shares no evaluation code with the metric's
// interpreter; and at rest against KDL's M, C and g with the band file's bounds.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "lwr4/lwr4_model.hpp"
#include "tauguard/calibration/metric/estimation_metric.hpp"
#include "metric_reference.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"
#include "tauguard/formats/robot/model_band.hpp"
#include "support/robots.hpp"

using namespace tauguard;
namespace gen = tauguard::generated::lwr4;

namespace {

constexpr int n = gen::kDof, nb = gen::kNumBaseParameters;

// sum_p |Y_jp(q, qd, qdd)| B_Theta[p] from the compiled base regressor.
Eigen::VectorXd generated_theta_term(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                     const std::vector<double>& b_theta) {
  double a[n], b[n], c[n], y[n * nb];
  for (int i = 0; i < n; ++i) {
    a[i] = q(i);
    b[i] = qd(i);
    c[i] = qdd(i);
  }
  gen::base_regressor(a, b, c, y);
  Eigen::VectorXd t = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) {
    for (int p = 0; p < nb; ++p) t(j) += std::abs(y[j * nb + p]) * b_theta[static_cast<std::size_t>(p)];
  }
  return t;
}

struct Lwr {
  robot::RobotDescription robot = test::shipped_robot("lwr4");
  dynamics::DerivedModel model = dynamics::derive(robot);
  robot::ModelBand band = robot::load_model_band(test::source_path("robots/lwr4_model_band.yaml"), robot,
                                                 model.base.independent.size());
  calibration::MetricBounds bounds = calibration::bounds_from_band(band, model);
};
const Lwr& lwr() {
  static const Lwr l;
  return l;
}

}  // namespace

TEST(EstimationMetricGenerated, TheBandFoldedIntoTheGeneratedModelIsTheOneUsed) {
  // The generated model was built from the same description and band file.
  ASSERT_EQ(lwr().model.base.independent.size(), static_cast<std::size_t>(nb));
  for (int p = 0; p < nb; ++p) {
    EXPECT_NEAR(lwr().model.base.values(p), gen::kBaseParameters[p], 1e-12) << p;
    EXPECT_NEAR(lwr().bounds.b_theta[static_cast<std::size_t>(p)], gen::kModelBandBTheta[p], 1e-14) << p;
  }
  for (int k = 0; k < gen::kNumPieces; ++k) EXPECT_EQ(lwr().bounds.b_q[static_cast<std::size_t>(k)], gen::kModelBandBQ[k]);
}

TEST(EstimationMetricGenerated, TheThetaTermMatchesTheGeneratedRegressor) {
  std::mt19937_64 rng(1);
  calibration::MetricIntegrand f(lwr().model, lwr().bounds);
  for (int s = 0; s < 20; ++s) {
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) {
      q(i) = std::uniform_real_distribution<double>(gen::kPositionMin[i], gen::kPositionMax[i])(rng);
      qd(i) = std::uniform_real_distribution<double>(-gen::kVelocityLimit[i], gen::kVelocityLimit[i])(rng);
      qdd(i) = std::uniform_real_distribution<double>(-gen::kAccelerationLimit[i], gen::kAccelerationLimit[i])(rng);
    }
    const Eigen::VectorXd expected = generated_theta_term(q, qd, qdd, lwr().bounds.b_theta);
    const Eigen::VectorXd got = f(q, qd, qdd).theta_term;
    for (int j = 0; j < n; ++j) EXPECT_NEAR(got(j), expected(j), 1e-11 * std::max(1.0, expected(j))) << s << " " << j;
  }
}

TEST(EstimationMetricGenerated, AtRestIsTheDurationTimesKdlAndGeneratedTerms) {
  const Eigen::VectorXd q = (Eigen::VectorXd(n) << 0.4, -0.6, 0.3, 1.0, -0.5, 0.7, 0.2).finished();
  std::ostringstream y;
  y << "format: tauguard-trajectory-1\nrobot: lwr4\nkind: via_points\nvia_points:\n  t_s: [0, 2.5]\n  q_rad:\n";
  for (int i = 0; i < n; ++i) y << "    - [" << q(i) << ", " << q(i) << "]\n";
  const auto tr = sim::load_trajectory_string(y.str(), "rest.yaml", lwr().robot);

  calibration::MetricIntegrand f(lwr().model, lwr().bounds);
  calibration::MetricOptions opt;
  opt.joint_weights = (Eigen::VectorXd(n) << 1, 2, 0, 0.5, 1, 1, 3).finished();
  const auto m = calibration::estimation_metric(f, *tr, opt);

  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  // At rest only the terms that do not vanish with the rates remain: |M_ji| B_qdd,i and the
  // Coriolis/centrifugal coefficients times their B_Q (both from KDL), and the gravity
  // regressor |Y_jp(q, 0, 0)| B_Theta,p (from the compiled code).
  const double a = opt.joint_weights.dot(test::reference_q_term(lwr().robot, q, lwr().bounds.b_q));
  const double b = opt.joint_weights.dot(generated_theta_term(q, zero, zero, lwr().bounds.b_theta));
  EXPECT_NEAR(m.q_term, 2.5 * a, 1e-9 * m.q_term);
  EXPECT_NEAR(m.theta_term, 2.5 * b, 1e-9 * m.theta_term);
  EXPECT_NEAR(m.em, 2.5 * (a + b), 1e-9 * m.em);
}
