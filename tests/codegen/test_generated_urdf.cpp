// A published URDF through the whole generator, with no C++ written for it: robots/ur5e.urdf
// (Universal Robots' UR5e) is a shipped robot (robots/ur5e_detector.yaml) whose model the
// build generates like every robot's, compiled, and checked here: the double model against orocos KDL's
// dynamics of the same URDF read without tauguard's importer (support/kdl_urdf.hpp), the
// integer-only twin against the double within its proven bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>

#include "support/kdl_urdf.hpp"
#include "support/model_eval.hpp"
#include "support/robots.hpp"
#include "support/test_files.hpp"
#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "ur5e/ur5e_model.hpp"
#include "ur5e/ur5e_model_fx.hpp"
#include "ur5e/ur5e_model_fx_bounds.hpp"

using namespace tauguard;
namespace G = tauguard::generated::ur5e;

namespace {

constexpr int n = G::kDof;
using Vec = Eigen::Matrix<double, n, 1>;

// The UR5e's moving joints, base first, as ur_macro.xacro names them.
const std::vector<std::string> kJoints = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                          "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};

struct State {
  double q[n], qd[n], qdd[n];
  Eigen::VectorXd Q() const { return Eigen::Map<const Vec>(q); }
  Eigen::VectorXd Qd() const { return Eigen::Map<const Vec>(qd); }
  Eigen::VectorXd Qdd() const { return Eigen::Map<const Vec>(qdd); }
};

// Uniform inside the generated model's own limits.
std::vector<State> states(int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  auto u = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  std::vector<State> out(static_cast<std::size_t>(count));
  for (State& x : out) {
    for (int i = 0; i < n; ++i) {
      x.q[i] = u(G::kPositionMin[i], G::kPositionMax[i]);
      x.qd[i] = u(-G::kVelocityLimit[i], G::kVelocityLimit[i]);
      x.qdd[i] = u(-G::kAccelerationLimit[i], G::kAccelerationLimit[i]);
    }
  }
  return out;
}

const test::UrdfKdlTree& kdl() {
  static const test::UrdfKdlTree tree(test::read_file(test::source_path("robots/ur5e.urdf")), "base_link", kJoints,
                                      Eigen::Vector3d(0, 0, -9.81));
  return tree;
}

template <std::size_t N>
Eigen::VectorXd vec(const double (&v)[N]) {
  return Eigen::Map<const Eigen::Matrix<double, static_cast<int>(N), 1>>(v);
}

}  // namespace

TEST(GeneratedUr5e, CarriesThePublishedLimitsAndTheImportersBaseParameters) {
  // Universal Robots' joint_limits.yaml (robots/ur5e.urdf's header): +-360 deg, the elbow
  // +-180 deg, 180 deg/s, 150 N m on the first three joints and 28 N m on the wrist; the
  // acceleration is the overrides file's 180 deg/s^2.
  for (int i = 0; i < n; ++i) {
    const double range = i == 2 ? std::numbers::pi : 2 * std::numbers::pi;
    EXPECT_DOUBLE_EQ(G::kPositionMin[i], -range) << i;
    EXPECT_DOUBLE_EQ(G::kPositionMax[i], range) << i;
    EXPECT_DOUBLE_EQ(G::kVelocityLimit[i], std::numbers::pi) << i;
    EXPECT_DOUBLE_EQ(G::kAccelerationLimit[i], std::numbers::pi) << i;
    EXPECT_DOUBLE_EQ(G::kTorqueLimit[i], i < 3 ? 150.0 : 28.0) << i;
  }
  // The generated constants are those of the description loaded here: the same count and
  // values of the base parameters.
  const auto model = dynamics::derive(robot::load_urdf(test::source_path("robots/ur5e.urdf"),
                                                       test::source_path("robots/ur5e_urdf_overrides.yaml")));
  ASSERT_EQ(static_cast<int>(model.base.independent.size()), G::kNumBaseParameters);
  EXPECT_EQ(G::kNumBaseParameters, 40);
  for (int k = 0; k < G::kNumBaseParameters; ++k) {
    EXPECT_NEAR(G::kBaseParameters[k], model.base.values(k), 1e-12 * std::max(1.0, std::abs(model.base.values(k))))
        << G::kBaseParameterNames[k];
  }
}

TEST(GeneratedUr5e, InverseDynamicsMassMatrixAndGravityAgreeWithKdlFromTheUrdf) {
  double worst_tau = 0, worst_mass = 0, worst_gravity = 0, worst_coriolis = 0, worst_regressor = 0;
  for (const State& x : states(200, 11)) {
    double tau[n], M[n * n], g[n], C[n * n], zero[n] = {}, tau_still[n], Yb[n * G::kNumBaseParameters];
    G::inverse_dynamics(x.q, x.qd, x.qdd, tau);
    G::mass_matrix(x.q, M);
    G::gravity(x.q, g);
    G::coriolis_matrix(x.q, x.qd, C);
    G::inverse_dynamics(x.q, zero, zero, tau_still);
    G::base_regressor(x.q, x.qd, x.qdd, Yb);
    const Eigen::VectorXd tau_kdl = kdl().inverse_dynamics(x.Q(), x.Qd(), x.Qdd());
    const Eigen::VectorXd g_kdl = kdl().gravity(x.Q());
    const Eigen::MatrixXd M_kdl = kdl().mass_matrix(x.Q());
    const Eigen::VectorXd Cqd_kdl = kdl().inverse_dynamics(x.Q(), x.Qd(), Eigen::VectorXd::Zero(n)) - g_kdl;
    const Eigen::MatrixXd Mg = Eigen::Map<const Eigen::Matrix<double, n, n, Eigen::RowMajor>>(M);
    const Eigen::MatrixXd Cg = Eigen::Map<const Eigen::Matrix<double, n, n, Eigen::RowMajor>>(C);
    const Eigen::MatrixXd Y =
        Eigen::Map<const Eigen::Matrix<double, n, G::kNumBaseParameters, Eigen::RowMajor>>(Yb);
    worst_tau = std::max(worst_tau, test::relative_error(vec(tau), tau_kdl, 1e-12));
    worst_mass = std::max(worst_mass, test::relative_error(Mg, M_kdl, 1e-12));
    worst_gravity = std::max(worst_gravity, test::relative_error(vec(g), g_kdl, 1e-12));
    worst_coriolis = std::max(worst_coriolis, test::relative_error(Cg * x.Qd(), Cqd_kdl, 1e-12));
    worst_regressor = std::max(worst_regressor, test::relative_error(Y * vec(G::kBaseParameters), tau_kdl, 1e-12));
    // At rest the torque is gravity alone, in the generated code as in KDL.
    EXPECT_LT(test::relative_error(vec(tau_still), g_kdl, 1e-12), 1e-9);
  }
  std::cout << "UR5e generated vs KDL, largest relative error over 200 states: tau " << worst_tau << ", M "
            << worst_mass << ", g " << worst_gravity << ", C qd " << worst_coriolis << ", Y_b theta_b "
            << worst_regressor << "\n";
  EXPECT_LT(worst_tau, 1e-9);
  EXPECT_LT(worst_mass, 1e-9);
  EXPECT_LT(worst_gravity, 1e-9);
  EXPECT_LT(worst_coriolis, 1e-9);
  EXPECT_LT(worst_regressor, 1e-9);
}

TEST(GeneratedUr5e, TheComparisonSeesAWrongBody) {
  // The reference is not blind to the model: KDL with the forearm's published mass 2.846 kg
  // changed to 2.9 kg disagrees with the generated code far above the 1e-9 above.
  std::string xml = test::read_file(test::source_path("robots/ur5e.urdf"));
  const std::string published = "<mass value=\"2.846\"/>";
  const auto at = xml.find(published);
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, published.size(), "<mass value=\"2.9\"/>");
  const test::UrdfKdlTree other(xml, "base_link", kJoints, Eigen::Vector3d(0, 0, -9.81));
  const State x = states(1, 12).front();
  double tau[n];
  G::inverse_dynamics(x.q, x.qd, x.qdd, tau);
  EXPECT_GT(test::relative_error(vec(tau), other.inverse_dynamics(x.Q(), x.Qd(), x.Qdd()), 1e-12), 1e-4);
  EXPECT_LT(test::relative_error(vec(tau), kdl().inverse_dynamics(x.Q(), x.Qd(), x.Qdd()), 1e-12), 1e-9);
}

TEST(GeneratedUr5e, FixedPointTwinStaysWithinItsProvenBounds) {
  // The UR5e is the robot whose 1e-22 node ranges (its published 2e-11 m offsets and
  // 1.570796327 rad roll) once stopped the fixed-point plan; its twin must now keep every
  // proven bound without saturating inside the declared ranges.
  double worst_ratio_obs = 0, worst_ratio_tau = 0, worst_obs = 0, worst_tau = 0;
  bool saturated = false;
  // The error beyond the double reference's own rounding, as a share of the proven bound (an
  // output proven exact, bound 0, must be exact).
  auto ratio = [](double err, double reference, double bound) {
    const double excess = std::max(0.0, err - 1e-12 * (1 + std::abs(reference)));
    return bound > 0 ? excess / bound : (excess > 0 ? std::numeric_limits<double>::infinity() : 0.0);
  };
  for (const State& x : states(100000, 13)) {
    std::int32_t rq[n], rqd[n], rqdd[n];
    for (int i = 0; i < n; ++i) {
      rq[i] = static_cast<std::int32_t>(std::llround(std::ldexp(x.q[i], G::kAngleFrac)));
      rqd[i] = static_cast<std::int32_t>(std::llround(std::ldexp(x.qd[i], G::kQdFrac[i])));
      rqdd[i] = static_cast<std::int32_t>(std::llround(std::ldexp(x.qdd[i], G::kQddFrac[i])));
    }
    fx::Status st;
    std::int32_t obs[3 * n], tau[n];
    G::observer_terms_fx(rq, rqd, obs, st);
    G::inverse_dynamics_fx(rq, rqd, rqdd, tau, st);
    saturated = saturated || st.saturated;
    double obs_d[3 * n], tau_d[n];
    // The double model at the real state: the proven bounds include the inputs' quantisation.
    G::observer_terms(x.q, x.qd, obs_d);
    G::inverse_dynamics(x.q, x.qd, x.qdd, tau_d);
    for (int k = 0; k < 3 * n; ++k) {
      const double err = std::abs(std::ldexp(static_cast<double>(obs[k]), -G::k_observer_terms_frac[k]) - obs_d[k]);
      worst_obs = std::max(worst_obs, err);
      worst_ratio_obs = std::max(worst_ratio_obs, ratio(err, obs_d[k], G::fx_bounds::k_observer_terms_bound[k]));
    }
    for (int k = 0; k < n; ++k) {
      const double err = std::abs(std::ldexp(static_cast<double>(tau[k]), -G::k_inverse_dynamics_frac[k]) - tau_d[k]);
      worst_tau = std::max(worst_tau, err);
      worst_ratio_tau = std::max(worst_ratio_tau, ratio(err, tau_d[k], G::fx_bounds::k_inverse_dynamics_bound[k]));
    }
  }
  std::cout << "UR5e fixed vs double over 100000 states: observer_terms " << worst_obs << " (" << worst_ratio_obs
            << " of its bound), inverse_dynamics " << worst_tau << " (" << worst_ratio_tau << " of its bound)\n";
  EXPECT_FALSE(saturated);
  EXPECT_LE(worst_ratio_obs, 1.0);
  EXPECT_LE(worst_ratio_tau, 1.0);
  // Something was measured: a comparison of two identical zeros proves nothing.
  EXPECT_GT(worst_obs, 0.0);
  EXPECT_GT(worst_tau, 0.0);
}
