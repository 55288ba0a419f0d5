// The shipped default parameters: what they take from the robot files equals the loaded
// descriptions, the fixed-point configurations are built at compile time, and on the
// thesis's Chapter 5 LWR trajectory (Table 5.8, joints 1-3, quintic between via points)
// they raise no false alarm and detect a push, in both arithmetics.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "lwr4/lwr4_detector.hpp"
#include "puma560/puma560_detector.hpp"
#include "tauguard/firmware/detector/detector.hpp"
#include "lwr4/lwr4_detector.hpp"
#include "support/detector_harness.hpp"
#include "support/robots.hpp"

namespace tauguard::detector {
namespace {

// Compile-time quantisation: these are constant expressions.
static_assert(robots::lwr4::kFixedConfig.lag_phi[0].raw != 0);
static_assert(robots::puma560::kFixedConfig.tv_alpha[0].raw == FixedArith::signal(0.2212).raw);

TEST(DetectorDefaults, RobotFileValuesMatchTheDescriptions) {
  const auto lwr = test::shipped_robot("lwr4");
  for (int j = 0; j < 7; ++j) {
    const auto& joint = lwr.joints[j];
    EXPECT_EQ(robots::lwr4::kDefaults.motor_friction[j].coulomb_plus, joint.friction.coulomb_pos) << j;
    EXPECT_EQ(robots::lwr4::kDefaults.motor_friction[j].coulomb_minus, joint.friction.coulomb_neg) << j;
    EXPECT_NEAR(robots::lwr4::kDefaults.position_max[j], joint.limits.position_max + 0.035, 1e-12) << j;
    EXPECT_NEAR(robots::lwr4::kDefaults.velocity_max[j], joint.limits.velocity, 1e-12) << j;
    EXPECT_NEAR(robots::lwr4::kDefaults.motor_torque_max[j], 1.5 * joint.limits.torque, 1e-12) << j;
  }
  const auto puma = test::shipped_robot("puma560");
  for (int j = 0; j < 6; ++j) {
    const auto& f = puma.joints[j].friction;
    const auto& d = robots::puma560::kDefaults.motor_friction[j];
    if (f.lugre) {
      EXPECT_EQ(d.kind, FrictionKind::kLuGre) << j;
      EXPECT_EQ(d.sigma0, f.lugre->sigma0) << j;
      EXPECT_EQ(d.fs, f.lugre->stiction) << j;
      EXPECT_NEAR(d.alpha * f.lugre->stribeck_velocity, 1.0, 1e-12) << j;
    } else {
      EXPECT_EQ(d.kind, FrictionKind::kCoulombViscous) << j;
      EXPECT_EQ(d.coulomb_minus, f.coulomb_neg) << j;
    }
  }
}

// Quintic with zero velocity and acceleration at both ends, from a to b over [t0, t1].
double quintic(double a, double b, double t0, double t1, double t, int derivative) {
  const double T = t1 - t0, s = std::clamp((t - t0) / T, 0.0, 1.0), d = b - a;
  switch (derivative) {
    case 0: return a + d * (10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s);
    case 1: return d * (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / T;
    default: return d * (60 * s - 180 * s * s + 120 * s * s * s) / (T * T);
  }
}

// Thesis Table 5.8, the first three via points (deg): t = 0, 3, 15 s.
void table_5_8(double t, double (&q)[7], double (&qd)[7], double (&qdd)[7]) {
  constexpr double kT[3] = {0, 3, 15};
  constexpr double kQ[3][3] = {{0, 25, -168}, {0, 25, -6}, {0, 25, 88}};
  const int seg = t < kT[1] ? 0 : 1;
  for (int j = 0; j < 7; ++j) q[j] = qd[j] = qdd[j] = 0;
  for (int j = 0; j < 3; ++j) {
    const double a = kQ[j][seg] * M_PI / 180, b = kQ[j][seg + 1] * M_PI / 180;
    q[j] = quintic(a, b, kT[seg], kT[seg + 1], t, 0);
    qd[j] = quintic(a, b, kT[seg], kT[seg + 1], t, 1);
    qdd[j] = quintic(a, b, kT[seg], kT[seg + 1], t, 2);
  }
}

template <class Arith>
class DefaultsRun : public ::testing::Test {};
using Arithmetics = ::testing::Types<DoubleArith, FixedArith>;
TYPED_TEST_SUITE(DefaultsRun, Arithmetics);

// The plant is the generated model with the Table 2.2 friction (what the defaults assume),
// the detector differentiates Q28 angles; a 10 N m push on joint 2 from t = 10 s.
TYPED_TEST(DefaultsRun, Lwr4NoFalseAlarmOnTable5_8AndDetectsAPush) {
  auto cfg = std::make_unique<Config<TypeParam, 7>>(quantize<TypeParam>(robots::lwr4::kDefaults));
  auto det = std::make_unique<Detector<TypeParam, models::lwr4::Model<TypeParam>>>(*cfg);
  const double t_push = 10.0;
  int detected_cycle = -1;
  for (int k = 0; k < 10500; ++k) {
    const double t = k * 1e-3;
    double q[7], qd[7], qdd[7], tau[7];
    table_5_8(t, q, qd, qdd);
    generated::lwr4::inverse_dynamics(q, qd, qdd, tau);
    Input<TypeParam, 7> in;
    in.sequence = static_cast<std::uint32_t>(k);
    for (int j = 0; j < 7; ++j) {
      const auto& f = robots::lwr4::kDefaults.motor_friction[j];
      const double friction = qd[j] > 1e-9 ? f.coulomb_plus : (qd[j] < -1e-9 ? f.coulomb_minus : 0.0);
      const double tau_c = (j == 1 && t >= t_push) ? 10.0 : 0.0;
      in.q[j] = TypeParam::angle(q[j]);
      in.tau_m[j] = TypeParam::signal(tau[j] + friction - tau_c);
      in.tau_s[j] = TypeParam::signal(tau[j] - tau_c);
    }
    const auto& o = det->step(in);
    ASSERT_EQ(o.faults, 0u) << "cycle " << k;
    if (t < t_push) {
      ASSERT_FALSE(o.collision) << "false alarm at t = " << t << " s, joint bits " << int(o.crossed[0]) << " "
                                << int(o.crossed[1]) << " " << int(o.crossed[2]);
    } else if (o.collision && detected_cycle < 0) {
      detected_cycle = k;
      EXPECT_EQ(o.candidate_joint, 1);
    }
  }
  ASSERT_GE(detected_cycle, 0) << "the push was not detected";
  EXPECT_LT((detected_cycle - 10000) * 1e-3, 0.05) << "detection delay";
}

}  // namespace
}  // namespace tauguard::detector
