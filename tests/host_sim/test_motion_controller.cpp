// The PID controller on a plant simulated here: independent unit masses under gravity-like
// loads, q_i'' = tau_i - g_i(q) (+ an optional disturbance), integrated with substeps
// between control periods.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tauguard/host_sim/motion/controller.hpp"
#include "tauguard/host_sim/motion/gains.hpp"
#include "tauguard/formats/trajectory/via_points.hpp"

namespace tauguard::sim {
namespace {

constexpr double kPeriod = 1e-3;

Vec vec(std::initializer_list<double> v) {
  Vec out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

// A load that depends on the position, as gravity does.
Vec gravity(const Vec& q) {
  Vec g(q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) g[i] = 9.81 * std::cos(q[i]) * (1.0 + static_cast<double>(i));
  return g;
}

struct Plant {
  Vec q, qd;
  Vec disturbance;
  void step(const Vec& tau) {
    const int sub = 10;
    const double h = kPeriod / sub;
    for (int k = 0; k < sub; ++k) {  // semi-implicit Euler
      qd += h * (tau - gravity(q) + disturbance);
      q += h * qd;
    }
  }
};

// Runs `seconds` of closed loop from rest at q0 with qd_est the backward difference of q.
Plant run(PidController& c, const Trajectory& tr, const Vec& q0, double seconds, const Vec& disturbance,
          Vec* last_tau = nullptr) {
  Plant p{q0, Vec::Zero(q0.size()), disturbance};
  Vec q_prev = q0;
  const auto steps = static_cast<long>(std::lround(seconds / kPeriod));
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * kPeriod;
    const Vec qd_est = (p.q - q_prev) / kPeriod;
    q_prev = p.q;
    const Vec tau = c.update(tr.at(t), p.q, qd_est);
    if (last_tau) *last_tau = tau;
    p.step(tau);
  }
  return p;
}

ControllerConfig pd_config() {
  ControllerConfig cfg;
  // omega_n = 10 rad/s, critically damped, on a unit mass.
  cfg.gains = {vec({100, 100}), vec({0, 0}), vec({20, 20})};
  cfg.period = kPeriod;
  cfg.torque_limit = vec({200, 200});
  cfg.gravity = gravity;
  return cfg;
}

TEST(PidController, PdWithExactGravityCompensationConvergesToTheSetPoint) {
  PidController c(pd_config());
  const ViaPointTrajectory hold({0}, {vec({0.7, -0.4})});
  const Plant p = run(c, hold, vec({0, 0}), 3.0, vec({0, 0}));
  EXPECT_NEAR(p.q[0], 0.7, 1e-6);
  EXPECT_NEAR(p.q[1], -0.4, 1e-6);
  EXPECT_NEAR(p.qd.norm(), 0, 1e-5);
}

TEST(PidController, PdWithoutCompensationSagsByGOverKp) {
  // The control's own check: without g_hat the steady error is g(q) / kp, so the
  // compensation above really is what removes it.
  ControllerConfig cfg = pd_config();
  cfg.gravity = nullptr;
  PidController c(cfg);
  const ViaPointTrajectory hold({0}, {vec({0.7, -0.4})});
  const Plant p = run(c, hold, vec({0.7, -0.4}), 5.0, vec({0, 0}));
  // Steady state: kp (q_ref - q) = g(q).
  EXPECT_NEAR(100 * (0.7 - p.q[0]), gravity(p.q)[0], 1e-6);
  EXPECT_GT(0.7 - p.q[0], 0.05);
}

TEST(PidController, FollowsAViaPointTrajectory) {
  PidController c(pd_config());
  const ViaPointTrajectory tr({0, 1, 2}, {vec({0, 0}), vec({0.5, -0.5}), vec({0.2, 0.1})});
  const Plant p = run(c, tr, vec({0, 0}), 4.0, vec({0, 0}));
  EXPECT_NEAR(p.q[0], 0.2, 1e-6);
  EXPECT_NEAR(p.q[1], 0.1, 1e-6);
}

TEST(PidController, IntegralRemovesAConstantDisturbance) {
  ControllerConfig cfg = pd_config();
  cfg.gains.ki = vec({200, 200});
  PidController c(cfg);
  const ViaPointTrajectory hold({0}, {vec({0.3, 0.3})});
  const Plant p = run(c, hold, vec({0.3, 0.3}), 20.0, vec({-5, 8}));
  EXPECT_NEAR(p.q[0], 0.3, 1e-6);
  EXPECT_NEAR(p.q[1], 0.3, 1e-6);
  // The integral term carries the disturbance: ki I = -d.
  EXPECT_NEAR(200 * c.integral()[0], 5, 1e-4);
  EXPECT_NEAR(200 * c.integral()[1], -8, 1e-4);
}

TEST(PidController, OutputClampedToTheTorqueLimit) {
  PidController c(pd_config());
  Reference ref{vec({10, -10}), vec({0, 0}), vec({0, 0})};
  const Vec tau = c.update(ref, vec({0, 0}), vec({0, 0}));
  EXPECT_DOUBLE_EQ(tau[0], 200);
  EXPECT_DOUBLE_EQ(tau[1], -200);
  EXPECT_TRUE(c.saturated()[0] && c.saturated()[1]);
  // Within the limits nothing is clamped: kp e + g(q).
  ref.q = vec({0.1, 0.1});
  const Vec small = c.update(ref, vec({0, 0}), vec({0, 0}));
  EXPECT_DOUBLE_EQ(small[0], 10 + 9.81);
  EXPECT_FALSE(c.saturated()[0]);
}

// A joint pushed against a hard stop at -0.5 rad by a disturbance beyond the torque limit
// for 10 s, then released: returns the largest overshoot above the set point 0 after the
// release and checks the integral term against its clamp while held.
double overshoot_after_stop(const Vec& integral_limit, double* final_q) {
  ControllerConfig cfg = pd_config();
  cfg.gains.ki = vec({50, 50});
  cfg.torque_limit = vec({30, 30});
  cfg.integral_limit = integral_limit;
  cfg.gravity = nullptr;
  PidController c(cfg);
  const ViaPointTrajectory hold({0}, {vec({0, 0})});
  Plant p{vec({0, 0}), vec({0, 0}), vec({-40, 0})};
  Vec q_prev = p.q;
  double overshoot = 0;
  for (long k = 0; k < 30000; ++k) {
    if (k == 10000) p.disturbance = vec({0, 0});
    const Vec qd_est = (p.q - q_prev) / kPeriod;
    q_prev = p.q;
    const Vec tau = c.update(hold.at(0), p.q, qd_est);
    EXPECT_LE(std::abs(tau[0]), 30);
    p.step(tau);
    if (p.q[0] < -0.5) {  // the stop: inelastic
      p.q[0] = -0.5;
      p.qd[0] = std::max(0.0, p.qd[0]);
    }
    if (k < 10000)
      EXPECT_LE(std::abs(50 * c.integral()[0]), integral_limit[0] + 1e-9) << "cycle " << k;
    else
      overshoot = std::max(overshoot, p.q[0]);
  }
  *final_q = p.q[0];
  return overshoot;
}

TEST(PidController, AntiWindupClampLimitsTheIntegralAndTheOvershootAfterSaturation) {
  double q_clamped = 0, q_wound = 0;
  const double clamped = overshoot_after_stop(vec({10, 10}), &q_clamped);
  const double wound = overshoot_after_stop(vec({1e6, 1e6}), &q_wound);
  // Held at the stop, the unclamped integral reaches 0.5 rad x 10 s x 50 = 250 N m and keeps
  // the output saturated long after the release; the clamped one stops at 10 N m.
  EXPECT_GT(wound, 0.5);
  EXPECT_LT(clamped, 0.25 * wound);
  EXPECT_LT(clamped, 0.2);
  EXPECT_NEAR(q_clamped, 0, 1e-4);
}

TEST(PidController, CompensationTermsUseMeasuredQAndReferenceVelocity) {
  ControllerConfig cfg;
  cfg.gains = {vec({0}), vec({0}), vec({0})};
  cfg.period = kPeriod;
  cfg.torque_limit = vec({1000});
  Vec seen_q, seen_qd;
  cfg.gravity = [&](const Vec& q) {
    seen_q = q;
    return vec({1.0});
  };
  cfg.friction = [&](const Vec& qd) {
    seen_qd = qd;
    return vec({2.0});
  };
  cfg.inertia = [](const Vec&) {
    Mat m(1, 1);
    m(0, 0) = 3.0;
    return m;
  };
  PidController c(cfg);
  const Vec tau = c.update(Reference{vec({0.5}), vec({0.25}), vec({4})}, vec({0.1}), vec({-0.3}));
  EXPECT_DOUBLE_EQ(tau[0], 1.0 + 2.0 + 12.0);
  EXPECT_DOUBLE_EQ(seen_q[0], 0.1);
  EXPECT_DOUBLE_EQ(seen_qd[0], 0.25);
}

TEST(PidController, ConfigErrorsNameTheField) {
  ControllerConfig cfg = pd_config();
  cfg.torque_limit = vec({200, -1});
  try {
    PidController c(cfg);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("torque_limit[1] = -1 must be positive"), std::string::npos) << e.what();
  }
  cfg = pd_config();
  cfg.period = 0;
  EXPECT_THROW(PidController{cfg}, std::invalid_argument);
  cfg = pd_config();
  cfg.gains.kd = vec({1});
  EXPECT_THROW(PidController{cfg}, std::invalid_argument);
}

TEST(Gains, ThesisPresets) {
  const PidGains puma = puma560_table5_2();
  EXPECT_EQ(puma.dof(), 6);
  EXPECT_EQ(puma.kp.head(3), vec({4500, 12000, 2500}));
  EXPECT_EQ(puma.ki.head(3), vec({0.7, 0.5, 0.1}));
  EXPECT_EQ(puma.kd.head(3), vec({80, 80, 30}));
  const PidGains pd = lwr4_table5_6();
  EXPECT_EQ(pd.dof(), 7);
  EXPECT_EQ(pd.kp.head(3), vec({132, 1120, 124}));
  EXPECT_EQ(pd.kd.head(3), vec({13.2, 112, 12.4}));
  EXPECT_EQ(pd.ki.norm(), 0);
  // Joints 4-7 by the rule the thesis's joints 1-3 follow: P = 16 x FRI P, D = 0.1 P.
  const PidGains fri = lwr4_table2_1_fri();
  for (int j = 0; j < 7; ++j) {
    EXPECT_NEAR(pd.kp[j], 16 * fri.kp[j], 1e-9) << "joint " << j + 1;
    EXPECT_NEAR(pd.kd[j], 0.1 * pd.kp[j], 1e-9) << "joint " << j + 1;
  }
  EXPECT_EQ(fri.ki, vec({0.52, 4.37, 4.84, 1.56, 1.56, 2.0, 2.0}));
  EXPECT_EQ(fri.kd, vec({4.12, 35, 3.1, 12.5, 1.0, 0.8, 0.79}));
}

}  // namespace
}  // namespace tauguard::sim
