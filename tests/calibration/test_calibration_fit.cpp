// The fits on synthetic replays whose answer is known: least squares recovers gamma and
// eps_fr (or C) and the covering alpha from residuals generated with them; beta is the peak
// |r| times (1 + margin); a joint that never moves gets a warning and keeps its defaults.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "tauguard/calibration/fit/fits/decompositions.hpp"
#include "tauguard/calibration/fit/fits/fit.hpp"

namespace tauguard::calibration {
namespace {

constexpr double kT = 1e-3;

RobotDefaults two_joints(bool lwr) {
  RobotDefaults d;
  d.robot = "synthetic";
  d.dof = 2;
  d.observer_gain = {20, 20};
  for (int j = 0; j < 2; ++j) {
    JointCalibration k;
    k.set_number("constant", "beta", 9.0);
    k.set_choice("time_variant", "variant", lwr);
    k.set_number("time_variant", "alpha", 7.0);
    k.set_number("time_variant", "gamma", -0.5);
    k.set_number("time_variant", "eps_fr", 3.0);
    k.set_number("time_variant", "C", 4.0);
    d.joints.push_back(k);
  }
  return d;
}

struct Truth {
  double gamma, theta, alpha;
};

// rows cycles of a moving joint 0 whose residual is gamma h + theta x + delta, with delta
// made orthogonal to h and x (so that least squares recovers gamma and theta exactly) and
// scaled to peak at alpha (so that the covering alpha is alpha). x is the friction lag, or
// minus the sign lag for the eq. 5.39 variant. Joint 1 is held still.
Series synthetic(int rows, bool lwr, const Truth& truth) {
  Series s;
  s.file = "synthetic";
  s.resize(rows, 2);
  Eigen::VectorXd h(rows), x(rows), d(rows);
  for (int k = 0; k < rows; ++k) {
    const double t = k * kT;
    s.t[static_cast<std::size_t>(k)] = t;
    h[k] = 3 + 5 * std::sin(0.7 * t) + 2 * std::cos(2.3 * t);
    x[k] = 0.8 * std::sin(1.9 * t + 0.3) + 0.1 * std::sin(5.1 * t);
    d[k] = std::sin(13 * t) * std::cos(0.37 * t) + 0.3 * std::sin(41 * t);
  }
  Eigen::MatrixXd X(rows, 2);
  X << h, x;
  d -= X * linalg::pivoted_qr_solve(X, d);  // orthogonal to both regressors
  d *= truth.alpha / d.cwiseAbs().maxCoeff();
  const Eigen::VectorXd r = truth.gamma * h + truth.theta * x + d;
  for (int k = 0; k < rows; ++k) {
    const auto i0 = static_cast<std::size_t>(2 * k), i1 = i0 + 1;
    s.q[i0] = std::sin(0.5 * k * kT);
    s.q[i1] = 0.25;  // never moves
    s.h[i0] = h[k];
    s.h[i1] = 1.5;   // a constant gravity torque: h does not vary either
    s.r[i0] = r[k];
    s.r[i1] = 0.01 * std::sin(3.0 * k * kT);
    if (lwr) s.sign_lag[i0] = -x[k];
    else s.friction_lag[i0] = x[k];
  }
  return s;
}

TEST(CalibrationFit, LeastSquaresRecoversGammaEpsFrAndAlpha) {
  const Truth truth{-0.0456, -1.74, 0.2212};  // Table 5.3, joint 1
  FitOptions o;
  o.variant = TvVariant::kEpsFr;
  const FitResult f = fit({synthetic(8000, false, truth)}, two_joints(false), o);
  const JointFit& j = f.joints[0];
  EXPECT_FALSE(j.lwr);
  EXPECT_TRUE(j.gamma_fitted);
  EXPECT_TRUE(j.theta_fitted);
  EXPECT_NEAR(j.gamma, truth.gamma, 1e-10);
  EXPECT_NEAR(j.theta, truth.theta, 1e-10);
  EXPECT_NEAR(j.alpha_cover, truth.alpha, 1e-10);
  EXPECT_NEAR(j.alpha, 1.1 * truth.alpha, 1e-10);
}

TEST(CalibrationFit, LeastSquaresRecoversTheLwrVariantsC) {
  const Truth truth{0.0020, 0.2678, 2.0137};  // Table 5.7, joint 1
  FitOptions o;  // auto: the defaults use eq. 5.39
  const FitResult f = fit({synthetic(8000, true, truth)}, two_joints(true), o);
  const JointFit& j = f.joints[0];
  EXPECT_TRUE(j.lwr);
  EXPECT_NEAR(j.gamma, truth.gamma, 1e-10);
  EXPECT_NEAR(j.theta, truth.theta, 1e-10);
  EXPECT_NEAR(j.alpha_cover, truth.alpha, 1e-10);
}

TEST(CalibrationFit, BetaIsPeakResidualTimesOnePlusMargin) {
  Series s = synthetic(3000, false, {0.1, 0.5, 0.3});
  s.r[static_cast<std::size_t>(2 * 1234)] = -4.75;  // the peak, negative
  FitOptions o;
  o.margin = 0.25;
  const FitResult f = fit({s}, two_joints(false), o);
  EXPECT_DOUBLE_EQ(f.joints[0].r_peak, 4.75);
  EXPECT_DOUBLE_EQ(f.joints[0].beta, 4.75 * 1.25);
  const Calibration c = make_calibration(f, two_joints(false), kT, {20, 20}, o.margin);
  EXPECT_DOUBLE_EQ(*c.joints[0].number("constant", "beta"), 4.75 * 1.25);
  EXPECT_FALSE(c.joints[0].number("constant_sensor", "beta").has_value());  // no torque sensors
}

// Per-family margins (the sensitivity study widens each family until it is free of false
// alarms on validation data): each family takes its own, the others keep --margin.
TEST(CalibrationFit, FamilyMarginsReplaceTheMarginPerFamily) {
  const Truth truth{-0.0456, -1.74, 0.2212};
  Series s = synthetic(3000, false, truth);
  s.has_r_s = true;
  s.r_s.assign(s.r.size(), 0.0);
  s.r_s[static_cast<std::size_t>(2 * 100)] = 2.0;  // the r_s peak of joint 1
  FitOptions o;
  o.variant = TvVariant::kEpsFr;
  o.margin = 0.1;
  o.family_margin["constant_sensor"] = 1.0;
  o.family_margin["time_variant"] = 0.5;
  const FitResult f = fit({s}, two_joints(false), o);
  const JointFit& j = f.joints[0];
  EXPECT_DOUBLE_EQ(j.beta, 1.1 * j.r_peak);        // constant: the common margin
  EXPECT_DOUBLE_EQ(j.beta_s, 2.0 * 2.0);           // constant_sensor: 1.0
  EXPECT_NEAR(j.alpha, 1.5 * truth.alpha, 1e-10);  // time_variant: 0.5
  EXPECT_DOUBLE_EQ(o.margin_for("velocity"), 0.1);
}

// The model-based band's constant (eq. 3.36's |tau~_L| + |tau~_fr| + B_d): the smallest
// c >= 0 with which generated band + c covers (1 + margin) |tau_c| at every cycle. The
// replay ran with the defaults' constant c0, so the generated band is B_c - c0. A joint whose
// generated band already covers its tau_c gets 0; replays without the band fit nothing.
TEST(CalibrationFit, ModelBasedConstantCoversTheDirectEstimateWithTheMargin) {
  Series s = synthetic(3000, false, {0.1, 0.5, 0.3});
  RobotDefaults d = two_joints(false);
  const double c0 = 0.5;
  for (auto& j : d.joints) j.set_number("model_based", "constant", c0);
  FitOptions o;
  o.margin = 0.2;
  EXPECT_FALSE(fit({s}, d, o).joints[0].model_based_fitted);  // not replayed with the band
  s.has_model_band = true;
  const auto mb = static_cast<std::size_t>(Band::kModelBased);
  for (int k = 0; k < s.rows; ++k) {
    const auto i0 = static_cast<std::size_t>(2 * k), i1 = i0 + 1;
    const double generated = 1.0 + 0.5 * std::sin(0.9 * k * kT);
    s.tau_c[i0] = 0.8 * std::cos(1.3 * k * kT);
    s.upper[mb][i0] = generated + c0;
    s.lower[mb][i0] = -(generated + c0);
    s.tau_c[i1] = 0.1;  // well inside its band of 2 + c0
    s.upper[mb][i1] = 2.0 + c0;
    s.lower[mb][i1] = -(2.0 + c0);
  }
  s.tau_c[static_cast<std::size_t>(2 * 777)] = -2.5;  // the worst cycle of joint 1
  const double generated_777 = 1.0 + 0.5 * std::sin(0.9 * 777 * kT);
  const FitResult f = fit({s}, d, o);
  ASSERT_TRUE(f.joints[0].model_based_fitted);
  EXPECT_DOUBLE_EQ(f.joints[0].tau_c_peak, 2.5);
  EXPECT_NEAR(f.joints[0].model_band_constant, 1.2 * 2.5 - generated_777, 1e-12);
  EXPECT_EQ(f.joints[1].model_band_constant, 0.0);
  // Into the calibration file, and the check with it in force: nothing outside.
  const Calibration c = make_calibration(f, d, kT, {20, 20}, o.margin);
  ASSERT_TRUE(c.joints[0].number("model_based", "constant").has_value());
  EXPECT_DOUBLE_EQ(*c.joints[0].number("model_based", "constant"), f.joints[0].model_band_constant);
  for (int k = 0; k < s.rows; ++k) {
    const auto i0 = static_cast<std::size_t>(2 * k);
    s.upper[mb][i0] += f.joints[0].model_band_constant - c0;
    s.lower[mb][i0] = -s.upper[mb][i0];
  }
  const auto checks = check_bands(s);
  EXPECT_EQ(checks[0][mb].outside, 0);
  EXPECT_NEAR(checks[0][mb].peak_ratio, 1 / 1.2, 1e-12);
}

TEST(CalibrationFit, JointThatNeverMovesKeepsItsDefaultsWithAWarning) {
  FitOptions o;
  o.variant = TvVariant::kEpsFr;
  const FitResult f = fit({synthetic(3000, false, {0.1, 0.5, 0.3})}, two_joints(false), o);
  const JointFit& still = f.joints[1];
  EXPECT_FALSE(still.theta_fitted);
  EXPECT_FALSE(still.gamma_fitted);
  EXPECT_EQ(still.theta, 3.0);   // the default eps_fr
  EXPECT_EQ(still.gamma, -0.5);  // the default gamma
  ASSERT_EQ(f.warnings.size(), 2u);
  EXPECT_NE(f.warnings[0].find("joint 2: moves only 0 rad"), std::string::npos) << f.warnings[0];
  EXPECT_NE(f.warnings[0].find("eps_fr (eq. 5.33) cannot be identified"), std::string::npos) << f.warnings[0];
  EXPECT_NE(f.warnings[0].find("keeps its default 3"), std::string::npos) << f.warnings[0];
  EXPECT_NE(f.warnings[1].find("joint 2: h spans only 0 N m"), std::string::npos) << f.warnings[1];
  EXPECT_NE(f.warnings[1].find("gamma cannot be identified"), std::string::npos) << f.warnings[1];
  // alpha still covers the residual about the default centre: gamma h + eps_fr x = -0.75.
  double peak = 0;
  for (int k = 0; k < 3000; ++k) peak = std::max(peak, std::fabs(0.01 * std::sin(3.0 * k * kT) + 0.75));
  EXPECT_NEAR(still.alpha_cover, peak, 1e-12);
  // The calibration file leaves the unidentified values out, so the defaults stay in force.
  const Calibration c = make_calibration(f, two_joints(false), kT, {20, 20}, o.margin);
  EXPECT_TRUE(c.joints[0].number("time_variant", "eps_fr").has_value());
  EXPECT_FALSE(c.joints[1].number("time_variant", "eps_fr").has_value());
  EXPECT_FALSE(c.joints[1].number("time_variant", "gamma").has_value());
  EXPECT_TRUE(c.joints[1].number("time_variant", "alpha").has_value());
  EXPECT_EQ(c.notes, f.warnings);
}

// --held-joints defaults: a held joint (joint 2 never moves) has none of its bands on r
// fitted, one warning says so and names the default beta, and the file leaves them out (the
// defaults stay in force); its band on r_s is fitted as for any joint. The moving joint is
// fitted as before.
TEST(CalibrationFit, HeldJointKeepsItsDefaultsOnRWhenAskedAndIsFittedOnRs) {
  FitOptions o;
  o.variant = TvVariant::kEpsFr;
  o.held_joints = HeldJoints::kDefaultsOnR;
  Series s = synthetic(3000, false, {0.1, 0.5, 0.3});
  s.has_r_s = true;
  for (int k = 0; k < 3000; ++k) {
    s.r_s[static_cast<std::size_t>(2 * k)] = 0.5 * std::sin(2.0 * k * kT);
    s.r_s[static_cast<std::size_t>(2 * k + 1)] = 0.04 * std::cos(7.0 * k * kT);  // the sensor's floor at rest
  }
  const FitResult f = fit({s}, two_joints(false), o);
  const JointFit& moving = f.joints[0];
  const JointFit& still = f.joints[1];
  EXPECT_FALSE(moving.held);
  EXPECT_TRUE(still.held);
  EXPECT_EQ(still.motion_rad, 0.0);
  EXPECT_TRUE(fits_band(moving, Band::kConstant));
  EXPECT_TRUE(fits_band(moving, Band::kTimeVariant));
  EXPECT_FALSE(fits_band(still, Band::kConstant));
  EXPECT_FALSE(fits_band(still, Band::kTimeVariant));
  EXPECT_FALSE(fits_band(still, Band::kVelocity));
  EXPECT_TRUE(fits_band(still, Band::kConstantSensor));
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(f.warnings[0].find("joint 2: held in the training logs (moves only 0 rad < 0.02)"), std::string::npos)
      << f.warnings[0];
  EXPECT_NE(f.warnings[0].find("keep the robot's defaults (constant beta 9 N m)"), std::string::npos) << f.warnings[0];
  EXPECT_NE(f.warnings[0].find("its bands on r_s are fitted"), std::string::npos) << f.warnings[0];
  const Calibration c = make_calibration(f, two_joints(false), kT, {20, 20}, o.margin);
  EXPECT_TRUE(c.joints[0].number("constant", "beta").has_value());
  EXPECT_TRUE(c.joints[0].number("time_variant", "alpha").has_value());
  EXPECT_TRUE(c.joints[0].number("time_variant", "eps_fr").has_value());
  EXPECT_FALSE(c.joints[1].number("constant", "beta").has_value());
  EXPECT_FALSE(c.joints[1].number("time_variant", "alpha").has_value());
  EXPECT_FALSE(c.joints[1].number("time_variant", "gamma").has_value());
  EXPECT_FALSE(c.joints[1].number("time_variant", "eps_fr").has_value());
  EXPECT_FALSE(c.joints[1].choice("time_variant", "variant").has_value());
  ASSERT_TRUE(c.joints[1].number("constant_sensor", "beta").has_value());
  double peak = 0;
  for (int k = 0; k < 3000; ++k) peak = std::max(peak, std::fabs(0.04 * std::cos(7.0 * k * kT)));
  EXPECT_DOUBLE_EQ(*c.joints[1].number("constant_sensor", "beta"), 1.1 * peak);
  EXPECT_EQ(c.notes, f.warnings);
  // The default (HeldJoints::kFit) fits the same joint's bands on r.
  o.held_joints = HeldJoints::kFit;
  const FitResult fitted = fit({s}, two_joints(false), o);
  EXPECT_FALSE(fitted.joints[1].held);
  EXPECT_TRUE(fits_band(fitted.joints[1], Band::kConstant));
  EXPECT_TRUE(make_calibration(fitted, two_joints(false), kT, {20, 20}, o.margin).joints[1].number("constant", "beta").has_value());
}

TEST(CalibrationFit, TwoLogsFitAsOne) {
  const Truth truth{0.2, -0.9, 0.4};
  const Series a = synthetic(6000, false, truth);
  // The same data cut in two logs gives the same least-squares problem.
  Series first = a, second = a;
  first.resize(2500, 2);
  second.resize(3500, 2);
  for (std::vector<double> Series::*v : {&Series::q, &Series::h, &Series::r, &Series::friction_lag}) {
    std::copy((a.*v).begin(), (a.*v).begin() + 5000, (first.*v).begin());
    std::copy((a.*v).begin() + 5000, (a.*v).end(), (second.*v).begin());
  }
  FitOptions o;
  o.variant = TvVariant::kEpsFr;
  const FitResult one = fit({a}, two_joints(false), o), two = fit({first, second}, two_joints(false), o);
  EXPECT_NEAR(two.joints[0].gamma, one.joints[0].gamma, 1e-12);
  EXPECT_NEAR(two.joints[0].theta, one.joints[0].theta, 1e-12);
  EXPECT_NEAR(two.joints[0].alpha_cover, one.joints[0].alpha_cover, 1e-12);
}

TEST(CalibrationFit, BandCheckCountsCyclesOutside) {
  Series s;
  s.resize(5, 1);
  const double r[5] = {0, 0.5, 1.5, -2.5, 1.0};
  const int cst = static_cast<int>(Band::kConstant), tv = static_cast<int>(Band::kTimeVariant);
  for (int k = 0; k < 5; ++k) {
    s.r[static_cast<std::size_t>(k)] = r[k];
    s.lower[cst][static_cast<std::size_t>(k)] = -1;  // constant: +-1
    s.upper[cst][static_cast<std::size_t>(k)] = 1;
    s.lower[tv][static_cast<std::size_t>(k)] = 0;   // time-variant: [0, 2], centre 1
    s.upper[tv][static_cast<std::size_t>(k)] = 2;
  }
  const auto c = check_bands(s);
  EXPECT_EQ(c[0][cst].outside, 2);  // 1.5 and -2.5; 1.0 is on the edge, inside
  EXPECT_DOUBLE_EQ(c[0][cst].peak_ratio, 2.5);
  EXPECT_EQ(c[0][tv].outside, 1);  // -2.5
  EXPECT_DOUBLE_EQ(c[0][tv].peak_ratio, 3.5);
  EXPECT_EQ(c[0][static_cast<int>(Band::kConstantSensor)].cycles, 0);   // no sensor residual
}

}  // namespace
}  // namespace tauguard::calibration
