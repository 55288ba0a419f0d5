// The detector's monitors and decision: every fault code triggers and asserts the safe
// output in the cycle it is seen; the collision flag latches until reset; the combination
// rules, the contact level, the candidate link and the first-detection cycle.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tauguard/firmware/detector/detector.hpp"
#include "lwr4/lwr4_detector.hpp"
#include "support/detector_harness.hpp"
#include "support/robots.hpp"

namespace tauguard::detector {
namespace {

constexpr int kN = 7;
constexpr double kT = 1e-3;
constexpr double kKI = 20.0;

template <class Arith>
struct Bench {
  using Det = Detector<Arith, models::lwr4::Model<Arith>>;
  std::unique_ptr<Parameters<kN>> params;
  std::unique_ptr<Config<Arith, kN>> cfg;
  std::unique_ptr<Det> det;
  double q[kN] = {0.1, 0.5, -0.2, -0.8, 0.3, 0.6, 0.0};
  double tau_c[kN] = {};
  std::uint32_t seq = 0;

  explicit Bench(void (*adjust)(Parameters<kN>&) = nullptr) {
    params = test::base_parameters_for<kN>(test::shipped_robot("lwr4"), kT, kKI);
    params->has_torque_sensors = true;
    for (int j = 0; j < kN; ++j) {
      params->enabled[int(Family::kConstant)][j] = true;
      params->constant_beta[j] = 1.0;
      params->constant_sensor_beta[j] = 1.0;
      params->tv_alpha[j] = 2.0;
    }
    if (adjust) adjust(*params);
    cfg = std::make_unique<Config<Arith, kN>>(quantize<Arith>(*params));
    det = std::make_unique<Det>(*cfg);
  }

  // The arm at rest at q, motor torque = gravity - tau_c, sensors read the same.
  Input<Arith, kN> input() {
    double zero[kN] = {}, g[kN];
    generated::lwr4::inverse_dynamics(q, zero, zero, g);
    Input<Arith, kN> in;
    in.sequence = seq++;
    for (int j = 0; j < kN; ++j) {
      in.q[j] = Arith::angle(q[j]);
      in.tau_m[j] = Arith::signal(g[j] - tau_c[j]);
      in.tau_s[j] = Arith::signal(g[j] - tau_c[j]);
    }
    return in;
  }
  const Output<Arith, kN>& step() { return det->step(input()); }
  void run(int cycles) {
    for (int i = 0; i < cycles; ++i) {
      const auto& o = step();
      ASSERT_EQ(o.faults, 0u) << "unexpected fault in warm-up cycle " << o.cycle;
      ASSERT_FALSE(o.safe_output);
    }
  }
};

template <class Arith>
class DetectorMonitors : public ::testing::Test {};
using Arithmetics = ::testing::Types<DoubleArith, FixedArith>;
TYPED_TEST_SUITE(DetectorMonitors, Arithmetics);

// Expect `fault` in this output, with the safe output asserted in the same cycle. Other
// codes may come with it where the bad value propagates: in fixed point a state beyond the
// model's declared range also saturates the generated code's input clamp.
template <class Arith>
void expect_fault(const Output<Arith, kN>& o, std::uint32_t fault, std::uint32_t may_accompany = 0) {
  EXPECT_EQ(o.faults & ~may_accompany, fault);
  EXPECT_TRUE(o.latched_faults & fault);
  EXPECT_TRUE(o.safe_output);
}

TYPED_TEST(DetectorMonitors, StaleInput) {
  Bench<TypeParam> b;
  b.run(10);
  auto in = b.input();
  for (int repeat = 0; repeat <= b.params->stale_cycles; ++repeat) {
    const auto& o = b.det->step(in);  // the same sample again and again
    if (repeat == 0) continue;        // the first one is the fresh sample
    if (repeat < b.params->stale_cycles + 1) {
      EXPECT_EQ(o.faults, 0u) << "repeat " << repeat;
    }
  }
  expect_fault(b.det->step(in), kFaultStaleInput);
}

TYPED_TEST(DetectorMonitors, SequenceJump) {
  Bench<TypeParam> b;
  b.run(10);
  b.seq += 3;
  expect_fault(b.step(), kFaultSequenceJump);
}

TYPED_TEST(DetectorMonitors, RawAngleOutOfRange) {
  Bench<TypeParam> b;
  b.run(10);
  auto in = b.input();
  in.q[2] = TypeParam::angle(b.params->position_max[2] + 0.01);
  expect_fault(b.det->step(in), kFaultRawOutOfRange, kFaultSaturation);
}

TYPED_TEST(DetectorMonitors, RawTorqueOutOfRange) {
  Bench<TypeParam> b;
  b.run(10);
  auto in = b.input();
  in.tau_s[5] = TypeParam::signal(-b.params->sensor_torque_max[5] - 1.0);
  const auto& o = b.det->step(in);
  EXPECT_TRUE(o.faults & kFaultRawOutOfRange);
  EXPECT_TRUE(o.safe_output);
}

TYPED_TEST(DetectorMonitors, ImplausibleVelocity) {
  Bench<TypeParam> b;
  b.run(10);
  auto in = b.input();
  in.qd[3] = TypeParam::signal(b.params->velocity_max[3] * 1.01);
  expect_fault(b.det->step(in), kFaultImplausibleVelocity, kFaultSaturation);
}

TYPED_TEST(DetectorMonitors, ImplausibleAcceleration) {
  Bench<TypeParam> b;
  b.run(10);
  auto in = b.input();
  in.qdd[6] = TypeParam::signal(-b.params->acceleration_max[6] * 1.01);
  expect_fault(b.det->step(in), kFaultImplausibleAcceleration, kFaultSaturation);
}

TYPED_TEST(DetectorMonitors, HalCheckFailed) {
  Bench<TypeParam> b;
  b.run(10);
  auto in = b.input();
  in.hal_fault = 0x5a;
  const auto& o = b.det->step(in);
  expect_fault(o, kFaultHalCheck);
  EXPECT_EQ(o.hal_fault, 0x5au);
}

// A torque of 2000 N m is within a (deliberately loose) plausibility limit but leaves the
// observer's Q20 range (+-2048) when added to the model terms: the store saturates.
TEST(DetectorMonitorsFixed, SaturationIsAFault) {
  Bench<FixedArith> b([](Parameters<kN>& p) {
    for (int j = 0; j < kN; ++j) p.motor_torque_max[j] = 2047;
  });
  b.run(10);
  auto in = b.input();
  in.tau_m[1] = FixedArith::signal(2047.0);
  const auto& o = b.det->step(in);
  EXPECT_TRUE(o.faults & kFaultSaturation);
  EXPECT_TRUE(o.safe_output);
}

TYPED_TEST(DetectorMonitors, FaultsLatchUntilResetAndResetCannotHideAnActiveFault) {
  Bench<TypeParam> b;
  b.run(10);
  auto in = b.input();
  in.hal_fault = 1;
  EXPECT_TRUE(b.det->step(in).safe_output);
  const auto& later = b.step();  // the fault has gone, the latch holds
  EXPECT_EQ(later.faults, 0u);
  EXPECT_TRUE(later.safe_output);
  auto still = b.input();
  still.hal_fault = 1;
  still.reset = true;  // reset while the fault is present: it latches again at once
  EXPECT_TRUE(b.det->step(still).safe_output);
  auto clear = b.input();
  clear.reset = true;
  const auto& o = b.det->step(clear);
  EXPECT_FALSE(o.safe_output);
  EXPECT_EQ(o.latched_faults, 0u);
}

// A 5 N m push on joints 2 and 4 first seen in cycle 101: r_j = 5 (1 - e^{-K_I t}) crosses
// the 1 N m band at t = ln(5/4)/K_I = 11.2 ms. The trapezoidal rule credits the push with
// half a sample in its first cycle, so cycle 101 + m holds r at t = (m + 1/2) T: the
// crossing is in cycle 101 + ceil(t/T - 1/2) = 112.
TYPED_TEST(DetectorMonitors, CollisionLatchesWithCandidateLinkAndFirstCycle) {
  Bench<TypeParam> b;
  b.run(100);
  b.tau_c[1] = 5.0;
  b.tau_c[3] = 5.0;
  std::uint32_t detected_at = 0;
  for (int i = 0; i < 40; ++i) {
    const auto& o = b.step();
    if (o.collision && detected_at == 0) detected_at = o.cycle;
  }
  const auto& o = b.det->output();
  EXPECT_TRUE(o.detected);
  EXPECT_EQ(o.first_detection_cycle, detected_at);
  const double t_cross = std::log(5.0 / 4.0) / kKI;
  EXPECT_EQ(detected_at, 101u + static_cast<std::uint32_t>(std::ceil(t_cross / kT - 0.5)));
  EXPECT_EQ(o.first_candidate_joint, 3) << "the most distal joint that crossed (joint 4)";
  EXPECT_EQ(o.crossed[1], family_bit(Family::kConstant));
  EXPECT_EQ(o.crossed[0], 0);
  // The push ends; the residual decays, the flag stays latched until a reset.
  b.tau_c[1] = b.tau_c[3] = 0;
  for (int i = 0; i < 400; ++i) b.step();
  EXPECT_FALSE(b.det->output().collision_now);
  EXPECT_TRUE(b.det->output().collision);
  EXPECT_TRUE(b.det->output().safe_output);
  auto in = b.input();
  in.reset = true;
  EXPECT_FALSE(b.det->step(in).collision);
  EXPECT_EQ(b.det->output().first_detection_cycle, detected_at) << "first detection is kept";
}

// Contact level at half the band: a 0.7 N m touch is reported every cycle, never latched.
TYPED_TEST(DetectorMonitors, ContactLevelIsReportedNotLatched) {
  Bench<TypeParam> b([](Parameters<kN>& p) { p.contact_ratio[int(Family::kConstant)] = 0.5; });
  b.run(50);
  b.tau_c[2] = 0.7;
  bool contact_seen = false;
  for (int i = 0; i < 300; ++i) {
    const auto& o = b.step();
    contact_seen |= (o.contact[2] & family_bit(Family::kConstant)) != 0;
    EXPECT_FALSE(o.collision);
  }
  EXPECT_TRUE(contact_seen);
  b.tau_c[2] = 0;
  for (int i = 0; i < 300; ++i) b.step();
  EXPECT_EQ(b.det->output().contact[2], 0) << "the contact report follows the residual";
}

// Combination rules with two families enabled: constant (beta = 1) and the sensor constant
// family with a band too wide to cross (beta_s = 50).
void two_families(Parameters<kN>& p) {
  for (int j = 0; j < kN; ++j) {
    p.enabled[int(Family::kConstantSensor)][j] = true;
    p.constant_sensor_beta[j] = 50;
  }
}

TYPED_TEST(DetectorMonitors, CombinationRules) {
  struct Case {
    Combination rule;
    Family named;
    int k;
    bool expect;
  };
  const Case cases[] = {
      {Combination::kAny, Family::kConstant, 1, true},
      {Combination::kNamed, Family::kConstant, 1, true},
      {Combination::kNamed, Family::kConstantSensor, 1, false},
      {Combination::kKOfN, Family::kConstant, 1, true},
      {Combination::kKOfN, Family::kConstant, 2, false},
  };
  for (const Case& c : cases) {
    static Case current;
    current = c;
    Bench<TypeParam> b([](Parameters<kN>& p) {
      two_families(p);
      p.combination = current.rule;
      p.named_family = current.named;
      p.k_of_n = current.k;
    });
    b.run(20);
    b.tau_c[1] = 5.0;
    for (int i = 0; i < 100; ++i) b.step();
    const auto& o = b.det->output();
    EXPECT_EQ(o.collision, c.expect) << "rule " << int(c.rule) << " k " << c.k;
    EXPECT_EQ(o.families_crossing, family_bit(Family::kConstant)) << "crossings are reported under every rule";
  }
}

}  // namespace
}  // namespace tauguard::detector
