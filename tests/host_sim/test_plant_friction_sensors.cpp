// The true plant's friction (Coulomb, LuGre), the sensor models and what the rigid plant's
// torque sensor reads, each checked on computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tauguard/firmware/detector/sigmoid.hpp"
#include "tauguard/host_sim/plant/friction.hpp"
#include "tauguard/host_sim/plant/plant.hpp"
#include "tauguard/host_sim/plant/sensors.hpp"
#include "support/robots.hpp"

namespace tauguard::sim {
namespace {

// Holds one joint at constant velocity (all others fixed) by integrating the LuGre state
// alone: the steady friction must be s(v) sign(v) + sigma2 v.
TEST(LuGre, SteadyStateAtConstantVelocity) {
  const auto puma = test::shipped_robot("puma560");
  const JointFriction f(puma, FrictionOptions{});
  ASSERT_TRUE(f.is_lugre(0));
  ASSERT_FALSE(f.is_lugre(3));
  const robot::LuGre& p = f.lugre(1);
  for (double v : {-1.0, -0.05, -0.01, 0.02, 0.3, 2.0}) {
    Vec qd = Vec::Zero(6), z = Vec::Zero(6), tau, zdot;
    qd(1) = v;
    // Explicit Euler at 1 % of the relaxation time s / (sigma0 |v|), for 40 of them.
    const double dt = 0.01 / lugre_rate(p, v);
    for (int k = 0; k < 4000; ++k) {
      f.evaluate(qd, z, tau, zdot);
      z += dt * zdot;
    }
    f.evaluate(qd, z, tau, zdot);
    const double s = p.coulomb + (p.stiction - p.coulomb) * std::exp(-std::abs(v) / p.stribeck_velocity);
    const double expect = std::copysign(s, v) + p.sigma2 * v;
    EXPECT_NEAR(tau(1), expect, 1e-9 * std::abs(expect)) << "v = " << v;
    EXPECT_NEAR(tau(1), lugre_steady_torque(p, v), 1e-9 * std::abs(expect));
    EXPECT_NEAR(z(1), std::copysign(s, v) / p.sigma0, 1e-12);
  }
  // The Stribeck curve: stiction at rest, Coulomb far from it.
  EXPECT_DOUBLE_EQ(lugre_stribeck(p, 0.0), p.stiction);
  EXPECT_NEAR(lugre_stribeck(p, 10.0), p.coulomb, 1e-12);
}

// A PUMA joint with LuGre, gravity off, pushed from rest by a constant torque: below
// stiction it must stop after the pre-sliding deflection, above it slides away.
struct Push {
  double q_at_2s = 0, q_at_4s = 0, qd_at_4s = 0;
};
Push push(double applied) {
  auto puma = test::shipped_robot("puma560");
  puma.gravity.setZero();
  PlantOptions o;
  o.control_period_s = 3e-3;
  Plant plant(puma, o);
  plant.reset(Vec::Zero(6), Vec::Zero(6));
  Vec tau = Vec::Zero(6);
  tau(0) = applied;
  Push r;
  for (int k = 1; k <= 1334; ++k) {
    plant.step(tau, nullptr);
    if (k == 667) r.q_at_2s = plant.q()(0);
  }
  r.q_at_4s = plant.q()(0);
  r.qd_at_4s = plant.qd()(0);
  return r;
}

TEST(LuGre, SticksBelowStictionSlidesAbove) {
  const auto puma = test::shipped_robot("puma560");
  const robot::LuGre& p = *puma.joints[0].friction.lugre;
  // Half the stiction: the bristles' (underdamped, zeta ~0.3) response stays below F_c.
  // The LuGre pre-sliding travel is (F_s / sigma0) ln(1 / (1 - tau / F_s)) = 2.2e-3 rad
  // quasi-statically; the inertia's overshoot adds to it.
  const Push half = push(0.5 * p.stiction);
  EXPECT_GT(half.q_at_4s, 0.0);
  EXPECT_LT(half.q_at_4s, 3.0 * (p.stiction / p.sigma0) * std::log(2.0));
  EXPECT_LT(std::abs(half.q_at_4s - half.q_at_2s), 1e-6);  // stopped, no creep
  EXPECT_LT(std::abs(half.qd_at_4s), 1e-5);
  // 80 % of stiction: the overshoot slips it a little, but it stops too.
  const Push most = push(0.8 * p.stiction);
  EXPECT_LT(most.q_at_4s, 0.05);
  EXPECT_LT(std::abs(most.q_at_4s - most.q_at_2s), 1e-5);
  // Above stiction it slides away: ~0.5 rad/s after 4 s against ~F_c.
  const Push above = push(1.3 * p.stiction);
  EXPECT_GT(above.q_at_4s, 1.0);
  EXPECT_GT(above.q_at_4s - above.q_at_2s, 0.5);
  std::printf("LuGre push: 0.5 F_s -> q = %.3g rad, 0.8 F_s -> %.3g rad, 1.3 F_s -> %.3g rad after 4 s\n",
              half.q_at_4s, most.q_at_4s, above.q_at_4s);
}

TEST(Coulomb, AsymmetricLevelsAndRegularisation) {
  const double cp = 0.49, cn = -0.31, eps = 0.01;
  EXPECT_NEAR(coulomb_regularised(cp, cn, 1.0, eps), cp, 1e-12);
  EXPECT_NEAR(coulomb_regularised(cp, cn, -1.0, eps), cn, 1e-12);
  EXPECT_DOUBLE_EQ(coulomb_regularised(cp, cn, 0.0, eps), 0.0);
  EXPECT_NEAR(coulomb_regularised(cp, cn, eps, eps), cp * std::tanh(1.0), 1e-15);
  // The LWR's joints: Coulomb only, both levels, and viscous is added on top (PUMA).
  const auto lwr = test::shipped_robot("lwr4");
  const JointFriction f(lwr, FrictionOptions{});
  Vec qd = Vec::Constant(7, 0.5), z = Vec::Zero(7), tau, zdot;
  f.evaluate(qd, z, tau, zdot);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(tau(i), lwr.joints[static_cast<std::size_t>(i)].friction.coulomb_pos, 1e-12);
  f.evaluate(-qd, z, tau, zdot);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(tau(i), lwr.joints[static_cast<std::size_t>(i)].friction.coulomb_neg, 1e-12);
  const auto puma = test::shipped_robot("puma560");
  const JointFriction fp(puma, FrictionOptions{});
  Vec v = Vec::Constant(6, -0.7), zz = Vec::Zero(6);
  fp.evaluate(v, zz, tau, zdot);
  EXPECT_NEAR(tau(4), puma.joints[4].friction.coulomb_neg + puma.joints[4].friction.viscous * -0.7, 1e-12);
  // Off means off.
  FrictionOptions off;
  off.enabled = false;
  JointFriction(puma, off).evaluate(v, zz, tau, zdot);
  EXPECT_EQ(tau.norm(), 0.0);
}

TEST(Coulomb, BadEpsThrows) {
  FrictionOptions o;
  o.coulomb_velocity_eps = 0;
  EXPECT_THROW(JointFriction(test::shipped_robot("lwr4"), o), std::invalid_argument);
}

TEST(Encoder, RoundsToNearestCount) {
  const double cpr = 1 << 20, step = 2 * std::numbers::pi / cpr;
  EXPECT_DOUBLE_EQ(quantise_angle(0.0, cpr), 0.0);
  EXPECT_DOUBLE_EQ(quantise_angle(0.49 * step, cpr), 0.0);
  EXPECT_DOUBLE_EQ(quantise_angle(0.51 * step, cpr), step);
  EXPECT_DOUBLE_EQ(quantise_angle(-2.6 * step, cpr), -3 * step);
  EXPECT_DOUBLE_EQ(quantise_angle(1000.2 * step, cpr), 1000 * step);
  // 12 counts per revolution: 30 degrees per count.
  EXPECT_NEAR(quantise_angle(0.3, 12.0), std::numbers::pi / 6, 1e-15);
  EXPECT_DOUBLE_EQ(quantise_angle(0.3, 0.0), 0.3);  // off
  // Through the plant.
  const auto lwr = test::shipped_robot("lwr4");
  PlantOptions o;
  o.sensors.encoder.counts_per_revolution = 4096;
  Plant plant(lwr, o);
  Vec q0 = Vec::Constant(7, 0.123456);
  plant.reset(q0, Vec::Zero(7));
  const double s = 2 * std::numbers::pi / 4096;
  for (int i = 0; i < 7; ++i) {
    const double counts = plant.measure().q_encoder(i) / s;
    EXPECT_NEAR(counts, std::round(counts), 1e-9);
    EXPECT_LE(std::abs(plant.measure().q_encoder(i) - q0(i)), 0.5 * s);
  }
}

TEST(TorqueSensor, BiasAndNoiseStatistics) {
  TorqueSensorOptions o;
  o.bias = Vec(2);
  o.bias << 0.5, -1.0;
  o.noise_stddev = Vec(2);
  o.noise_stddev << 0.2, 0.0;
  o.seed = 42;
  TorqueSensor s(2, o);
  const Vec tau_J = Vec::Constant(2, 3.0);
  const int N = 20000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < N; ++k) {
    const Vec y = s.read(tau_J);
    sum += y(0);
    sum2 += y(0) * y(0);
    ASSERT_DOUBLE_EQ(y(1), 2.0);
  }
  const double mean = sum / N, sd = std::sqrt(sum2 / N - mean * mean);
  // Standard error of the mean 0.2 / sqrt(2e4) = 1.4e-3; of the stddev ~1e-3.
  EXPECT_NEAR(mean, 3.5, 5e-3);
  EXPECT_NEAR(sd, 0.2, 5e-3);
}

TEST(TorqueSensor, DeterministicPerSeed) {
  TorqueSensorOptions o;
  o.noise_stddev = Vec::Constant(3, 0.1);
  o.seed = 7;
  TorqueSensor a(3, o), b(3, o);
  o.seed = 8;
  TorqueSensor c(3, o);
  const Vec x = Vec::Constant(3, 1.0);
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    const Vec ya = a.read(x), yb = b.read(x), yc = c.read(x);
    EXPECT_EQ(ya, yb);
    differs = differs || (ya - yc).norm() > 0;
  }
  EXPECT_TRUE(differs);
  // reset() restarts the sequence.
  TorqueSensor d(3, o);
  const Vec first = d.read(x);
  d.read(x);
  d.reset(x);
  EXPECT_EQ(d.read(x), first);
}

TEST(TorqueSensor, PlayHysteresis) {
  TorqueSensorOptions o;
  o.hysteresis_width = Vec::Constant(1, 0.4);
  TorqueSensor s(1, o);
  s.reset(Vec::Zero(1));
  auto r = [&](double x) { return s.read(Vec::Constant(1, x))(0); };
  EXPECT_DOUBLE_EQ(r(0.1), 0.0);   // inside the play: no change
  EXPECT_DOUBLE_EQ(r(0.2), 0.0);
  EXPECT_NEAR(r(1.0), 0.8, 1e-15);  // rising: lags by w/2
  EXPECT_NEAR(r(0.7), 0.8, 1e-15);  // reversal: held
  EXPECT_NEAR(r(-1.0), -0.8, 1e-15);  // falling: leads by w/2
  EXPECT_THROW(TorqueSensor(2, o), std::invalid_argument);  // width of size 1 for 2 joints
}

TEST(MotorDrive, ClipsToLimit) {
  const auto puma = test::shipped_robot("puma560");
  PlantOptions o;
  o.control_period_s = 3e-3;
  Plant plant(puma, o);
  plant.reset(Vec::Zero(6), Vec::Zero(6));
  Vec cmd(6);
  cmd << 500, -500, 10, -1, 100, 0;
  plant.step(cmd, nullptr);
  Vec expect(6);
  expect << 97.6, -186.4, 10, -1, 20.1, 0;
  EXPECT_LT((plant.measure().tau_m - expect).norm(), 1e-12);
}

TEST(PlantOptionsCheck, BadOptionsNameTheField) {
  const auto lwr = test::shipped_robot("lwr4");
  auto message = [&](PlantOptions o) {
    try {
      Plant p(lwr, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  PlantOptions o;
  o.substeps = 0;
  EXPECT_NE(message(o).find("substeps = 0"), std::string::npos) << message(o);
  o = PlantOptions{};
  o.control_period_s = -1e-3;
  EXPECT_NE(message(o).find("control_period_s"), std::string::npos);
  o = PlantOptions{};
  o.flexible = FlexibleJoints{Vec::Constant(7, 1e4), Vec::Constant(7, 10), Vec::Constant(7, 0.1)};
  o.flexible->stiffness(3) = -5;
  EXPECT_NE(message(o).find("flexible.stiffness[3] = -5"), std::string::npos) << message(o);
  o.flexible->stiffness = Vec::Constant(6, 1e4);
  EXPECT_NE(message(o).find("stiffness has size 6, expected 7"), std::string::npos) << message(o);
  o = PlantOptions{};
  o.sensors.torque_sensor.noise_stddev = Vec::Constant(7, -0.1);
  EXPECT_NE(message(o).find("noise_stddev[0]"), std::string::npos) << message(o);
  o = PlantOptions{};
  o.link_coulomb = Vec::Constant(3, 0.1);
  EXPECT_NE(message(o).find("link_coulomb has size 3"), std::string::npos) << message(o);
  Plant plant(lwr, PlantOptions{});
  EXPECT_THROW(plant.reset(Vec::Zero(6), Vec::Zero(7)), std::invalid_argument);
  EXPECT_THROW(plant.step(Vec::Zero(6), nullptr), std::invalid_argument);
}

// Rigid plant at rest under gravity compensation: the torque sensor reads exactly the
// gravity torque (no acceleration, no velocity, so no friction) and nothing moves.
TEST(RigidSensor, ReadsGravityTorqueAtRest) {
  const auto puma = test::shipped_robot("puma560");
  PlantOptions o;
  o.control_period_s = 3e-3;
  o.sensors.encoder.counts_per_revolution = 0;
  Plant plant(puma, o);
  Vec q0(6);
  q0 << 0.3, -0.5, 0.8, 0.1, 0.4, -0.2;
  plant.reset(q0, Vec::Zero(6));
  const Vec g = plant.model().gravity(q0);
  for (int k = 0; k < 100; ++k) plant.step(g, nullptr);
  EXPECT_LT((plant.q() - q0).norm(), 1e-12);
  ASSERT_TRUE(plant.measure().tau_s.has_value());
  EXPECT_LT((*plant.measure().tau_s - g).norm(), 1e-9 * g.norm());
  EXPECT_FALSE(plant.measure().theta_encoder.has_value());
}

// Rigid plant in steady motion: a computed-torque command that makes every joint move at
// constant velocity; the sensor reads tau_m - Ia qdd - tau_fr (qdd ~ 0 here but not zero
// on every joint since gravity and Coriolis change along the path; the relation is exact).
TEST(RigidSensor, ReadsMotorTorqueMinusRotorAndFriction) {
  const auto puma = test::shipped_robot("puma560");
  PlantOptions o;
  o.control_period_s = 3e-3;
  o.sensors.encoder.counts_per_revolution = 0;
  Plant plant(puma, o);
  Vec q0 = Vec::Zero(6), v = Vec::Constant(6, 0.4);
  plant.reset(q0, v);
  // Let the LuGre bristles settle at this velocity while holding it with the ideal torque.
  Vec Ia(6);
  for (int i = 0; i < 6; ++i) Ia(i) = puma.links[static_cast<std::size_t>(i)].rotor_inertia;
  for (int k = 0; k < 300; ++k) {
    Vec tau_fr(6), zdot;
    plant.friction().evaluate(plant.qd(), plant.lugre_z(), tau_fr, zdot);
    // Feedforward at the period's start plus a velocity loop for what changes within it.
    const Vec cmd = plant.model().inverse_dynamics(plant.q(), plant.qd(), Vec::Zero(6)) + tau_fr +
                    20.0 * (v - plant.qd());
    plant.step(cmd, nullptr);
  }
  EXPECT_LT((plant.qd() - v).norm(), 0.01);
  Vec tau_fr(6), zdot;
  plant.friction().evaluate(plant.qd(), plant.lugre_z(), tau_fr, zdot);
  const Vec expect = plant.measure().tau_m - Ia.cwiseProduct(plant.qdd()) - tau_fr;
  EXPECT_LT((*plant.measure().tau_s - expect).norm(), 1e-12 * expect.norm());
  // And the friction in it is the steady one: s(v) + sigma2 v on the LuGre joints.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(tau_fr(i), lugre_steady_torque(plant.friction().lugre(i), plant.qd()(i)), 0.02 * std::abs(tau_fr(i)));
  }
  // The link side sees tau_J = M qdd + c + g.
  const Vec link = plant.model().inverse_dynamics(plant.q(), plant.qd(), plant.qdd()) - Ia.cwiseProduct(plant.qdd());
  EXPECT_LT((*plant.measure().tau_s - link).norm(), 1e-9 * link.norm());
}

TEST(TorqueSensorOff, NoReading) {
  PlantOptions o;
  o.sensors.torque_sensor.enabled = false;
  Plant plant(test::shipped_robot("lwr4"), o);
  plant.step(Vec::Zero(7), nullptr);
  EXPECT_FALSE(plant.measure().tau_s.has_value());
}


// The Panda's joints carry Gaz et al.'s sigmoid: the plant's friction is the detector's own
// law (bit for bit, one function), its slope bound is the law's, and use_sigmoid = false
// falls back to the Coulomb levels written beside it.
TEST(Sigmoid, PlantFrictionIsTheDetectorsLaw) {
  const auto panda = test::shipped_robot("panda");
  const JointFriction f(panda, FrictionOptions{});
  FrictionOptions coulomb_only;
  coulomb_only.use_sigmoid = false;
  const JointFriction c(panda, coulomb_only);
  for (int j = 0; j < 7; ++j) {
    ASSERT_TRUE(f.is_sigmoid(j)) << j;
    EXPECT_FALSE(c.is_sigmoid(j)) << j;
    const robot::Sigmoid& p = f.sigmoid(j);
    EXPECT_DOUBLE_EQ(f.max_slope(j), p.phi1 * p.phi2 / 4) << j;
    for (double v : {-2.6, -0.4, -p.phi3, -0.001, 0.0, 0.003, 0.1, 1.7}) {
      Vec qd = Vec::Zero(7), z = Vec::Zero(7), tau, zdot;
      qd(j) = v;
      f.evaluate(qd, z, tau, zdot);
      EXPECT_EQ(tau(j), detector::sigmoid_friction(p.phi1, p.phi2, p.phi3, v)) << j << " " << v;
      EXPECT_EQ(zdot(j), 0.0);
      c.evaluate(qd, z, tau, zdot);
      const auto& fr = panda.joints[static_cast<std::size_t>(j)].friction;
      EXPECT_EQ(tau(j), coulomb_regularised(fr.coulomb_pos, fr.coulomb_neg, v, c.coulomb_velocity_eps(j))) << j;
    }
  }
}

// The Panda falling from a bent pose with no torque applied: the energy it loses is the work
// of its sigmoid friction, integrated here from the states the plant passes through, to the
// accuracy of that quadrature; with the Coulomb fallback it loses a different amount.
TEST(Sigmoid, FallingPandaLosesTheSigmoidsWork) {
  const auto panda = test::shipped_robot("panda");
  auto run = [&](bool sigmoid, double& lost, double& work) {
    PlantOptions o;
    o.friction.use_sigmoid = sigmoid;
    o.sensors.encoder.counts_per_revolution = 0;
    Plant plant(panda, o);
    Vec q0(7);
    q0 << 0.0, 0.3, 0.0, -1.5, 0.0, 1.8, 0.4;
    plant.reset(q0, Vec::Zero(7));
    const double e0 = plant.energy();
    const JointFriction& f = plant.friction();
    auto power = [&](const Vec& qd) {
      Vec tau, zdot;
      f.evaluate(qd, Vec::Zero(7), tau, zdot);
      return tau.dot(qd);
    };
    work = 0;
    double previous = power(plant.qd());
    for (int k = 0; k < 400; ++k) {  // 0.4 s: the arm swings, joints pass through zero velocity
      plant.step(Vec::Zero(7), nullptr);
      const double now = power(plant.qd());
      work += 0.5 * (previous + now) * o.control_period_s;
      previous = now;
    }
    lost = e0 - plant.energy();
  };
  double lost = 0, work = 0, lost_coulomb = 0, work_coulomb = 0;
  run(true, lost, work);
  run(false, lost_coulomb, work_coulomb);
  std::printf("falling Panda, 0.4 s: energy lost %.6g J, sigmoid friction work %.6g J; Coulomb fallback %.6g J\n",
              lost, work, lost_coulomb);
  // Measured: 1.254 J both, 1e-5 apart (the trapezoidal rule at 1 ms); the Coulomb levels are
  // the sigmoid's limits, so the fallback differs only where a joint is slow: by 0.9 %.
  EXPECT_GT(work, 0.05);  // the friction does real work
  EXPECT_NEAR(lost, work, 1e-4 * work);
  EXPECT_GT(std::abs(lost - lost_coulomb), 5e-3 * lost) << "the sigmoid must be what the plant used";
}

}  // namespace
}  // namespace tauguard::sim
