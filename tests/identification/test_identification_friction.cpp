// Friction from constant-velocity sweeps: plateaus found in prepared samples, the
// Coulomb C+ / C- and viscous fit, and LuGre's static parameters fitted to a Stribeck
// curve, all against the values the data were generated with.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tauguard/identification/friction/friction_fits.hpp"
#include "tauguard/identification/friction/friction_points.hpp"
#include "tauguard/identification/model/robot_model.hpp"

namespace tauguard::identification {
namespace {

TEST(IdentificationFriction, CoulombAndViscousFromPointsOfBothDirections) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.01);
  std::vector<FrictionPoint> pts;
  for (double v = 0.08; v <= 2.0; v += 0.16) {
    pts.push_back({v, 0.49 + 0.3 * v + g(rng), 1});
    pts.push_back({-v, -0.51 + 0.3 * -v + g(rng), 1});
  }
  const CoulombViscousFit f = fit_coulomb_viscous(pts);
  EXPECT_NEAR(f.coulomb_positive, 0.49, 4 * f.se_coulomb_positive);
  EXPECT_NEAR(f.coulomb_negative, -0.51, 4 * f.se_coulomb_negative);
  EXPECT_NEAR(f.viscous, 0.3, 4 * f.se_viscous);
  EXPECT_GT(f.se_viscous, 0.0);
  EXPECT_LT(f.se_coulomb_positive, 0.01);
  EXPECT_NEAR(f.residual_rms, 0.01, 0.005);
  pts.erase(std::remove_if(pts.begin(), pts.end(), [](const FrictionPoint& p) { return p.velocity < 0; }), pts.end());
  EXPECT_THROW(fit_coulomb_viscous(pts), std::invalid_argument);
}

TEST(IdentificationFriction, StribeckCurveGivesLuGreStaticParameters) {
  const StribeckFit truth{1.2, 1.8, 0.07, 0.4, 0, 0, true};
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g(0.0, 0.005);
  std::vector<FrictionPoint> pts;
  for (double v = 0.01; v <= 1.5; v *= 1.3) {
    pts.push_back({v, stribeck_torque(truth, v) + g(rng), 1});
    pts.push_back({-v, stribeck_torque(truth, -v) + g(rng), 1});
  }
  const StribeckFit f = fit_stribeck(pts);
  EXPECT_TRUE(f.converged);
  EXPECT_NEAR(f.coulomb, 1.2, 0.01);
  EXPECT_NEAR(f.stiction, 1.8, 0.02);
  EXPECT_NEAR(f.stribeck_velocity, 0.07, 0.005);
  EXPECT_NEAR(f.viscous, 0.4, 0.01);
  EXPECT_LT(f.residual_rms, 0.008);
}

TEST(IdentificationFriction, SweepPlateausGiveTheJointsFriction) {
  // PUMA joint 2 swept at +-0.4, +-0.8, +-1.2 rad/s with the others held; torques from the
  // model plus C+ / C- and viscous friction. Each cruise becomes one friction point.
  const RobotModel& robot = robot_model("puma560");
  const int joint = 1;
  Samples s;
  s.source = "sweep";
  s.dof = 6;
  const double dt = 0.01;
  double t = 0, q = -0.5;
  std::vector<double> pos(6, 0.1), vel(6, 0.0), acc(6, 0.0), tau(6);
  const auto push = [&](double v, double a) {
    pos[joint] = q;
    vel[joint] = v;
    acc[joint] = a;
    robot.inverse_dynamics(pos.data(), vel.data(), acc.data(), tau.data());
    if (v > 0) tau[joint] += robot.coulomb_positive[joint] + robot.viscous[joint] * v;
    if (v < 0) tau[joint] += robot.coulomb_negative[joint] + robot.viscous[joint] * v;
    s.t.push_back(t);
    s.q.insert(s.q.end(), pos.begin(), pos.end());
    s.qd.insert(s.qd.end(), vel.begin(), vel.end());
    s.qdd.insert(s.qdd.end(), acc.begin(), acc.end());
    s.tau.insert(s.tau.end(), tau.begin(), tau.end());
    t += dt;
    q += v * dt;
  };
  for (double speed : {0.4, 0.8, 1.2}) {
    for (double dir : {1.0, -1.0}) {
      for (int k = 0; k < 20; ++k) push(dir * speed * k / 20.0, dir * speed / 0.2);  // blend
      for (int k = 0; k < 80; ++k) push(dir * speed, 0.0);                           // cruise
      for (int k = 0; k < 30; ++k) push(0.0, 0.0);                                   // rest
    }
  }
  const auto pts = sweep_friction_points(robot, s, joint);
  ASSERT_EQ(pts.size(), 6u);
  for (const auto& p : pts) {
    const double expected = (p.velocity > 0 ? robot.coulomb_positive[joint] : robot.coulomb_negative[joint]) +
                            robot.viscous[joint] * p.velocity;
    EXPECT_NEAR(p.torque, expected, 1e-9) << p.velocity;
    EXPECT_EQ(p.samples, 80);
  }
  const CoulombViscousFit f = fit_coulomb_viscous(pts);
  EXPECT_NEAR(f.coulomb_positive, robot.coulomb_positive[joint], 1e-9);
  EXPECT_NEAR(f.coulomb_negative, robot.coulomb_negative[joint], 1e-9);
  EXPECT_NEAR(f.viscous, robot.viscous[joint], 1e-9);
}

}  // namespace
}  // namespace tauguard::identification
