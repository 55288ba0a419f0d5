// The generated integer-only model functions against the double ones they were planned
// from: the measured error of every output stays within its proven bound, no saturation
// occurs inside the declared ranges (random states and range corners), and a state outside
// the ranges raises the flag. toolchain/print-fixed-figures.sh runs 10^6 states through
// every function; this suite runs 10^6 through the observer's functions (release build)
// and 2*10^4 through the model-based threshold model_band_fx (5*10^3 for the others).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "lwr4/lwr4_model.hpp"
#include "lwr4/lwr4_model_fx.hpp"
#include "lwr4/lwr4_model_fx_bounds.hpp"
#include "lwr4_zero_pattern/lwr4_zero_pattern_model.hpp"
#include "lwr4_zero_pattern/lwr4_zero_pattern_model_fx.hpp"
#include "lwr4_zero_pattern/lwr4_zero_pattern_model_fx_bounds.hpp"
#include "puma560/puma560_model.hpp"
#include "puma560/puma560_model_fx.hpp"
#include "puma560/puma560_model_fx_bounds.hpp"
#include "puma560_shaft/puma560_shaft_model.hpp"
#include "puma560_shaft/puma560_shaft_model_fx.hpp"
#include "puma560_shaft/puma560_shaft_model_fx_bounds.hpp"
#include "panda/panda_model.hpp"
#include "panda/panda_model_fx.hpp"
#include "panda/panda_model_fx_bounds.hpp"
#include "support/fixed_models.hpp"
#include "support/robots.hpp"

TAUGUARD_FIXED_API(lwr4)
TAUGUARD_FIXED_API(lwr4_zero_pattern)
TAUGUARD_FIXED_API(puma560)
TAUGUARD_FIXED_API(puma560_shaft)
TAUGUARD_FIXED_API(panda)

using namespace tauguard;

namespace {

#ifdef TAUGUARD_SANITIZED
constexpr int kScale = 50;  // sanitizers are slow: 1/50 of the states
#else
constexpr int kScale = 1;
#endif

template <class Api>
class FixedModel : public ::testing::Test {};
using Apis = ::testing::Types<test::lwr4_fx_api, test::lwr4_zero_pattern_fx_api, test::puma560_fx_api,
                              test::puma560_shaft_fx_api, test::panda_fx_api>;
TYPED_TEST_SUITE(FixedModel, Apis);
// The robots with a model band (the functions of the model-based family).
template <class Api>
class FixedModelBand : public ::testing::Test {};
using BandApis = ::testing::Types<test::lwr4_fx_api, test::lwr4_zero_pattern_fx_api, test::puma560_fx_api,
                                  test::puma560_shaft_fx_api>;
TYPED_TEST_SUITE(FixedModelBand, BandApis);

}  // namespace

TYPED_TEST(FixedModel, ObserverFunctionsStayWithinTheirBoundsOverAMillionStates) {
  const int states = (std::string(TypeParam::name) == "lwr4" ? 1000000 : 100000) / kScale;
  const auto r = test::check_fixed<TypeParam>(test::shipped_robot(TypeParam::name), states, 1, test::kObserverFunctions);
  for (const auto& f : r) {
    EXPECT_LE(f.worst_ratio, 1.0) << f.name << ": measured " << f.worst_error << " against bound " << f.bound_at_worst;
    EXPECT_FALSE(f.saturated) << f.name;
    EXPECT_GT(f.worst_error, 0.0) << f.name << ": no error measured at all (a check that cannot fail?)";
  }
}

TYPED_TEST(FixedModel, RegressorFunctionsStayWithinTheirBounds) {
  const int states = (std::string(TypeParam::name) == "lwr4" ? 100000 : 20000) / kScale;
  const auto r = test::check_fixed<TypeParam>(test::shipped_robot(TypeParam::name), states, 2, test::kRegressorFunctions);
  for (const auto& f : r) {
    EXPECT_LE(f.worst_ratio, 1.0) << f.name << ": measured " << f.worst_error << " against bound " << f.bound_at_worst;
    EXPECT_FALSE(f.saturated) << f.name;
  }
}

TYPED_TEST(FixedModelBand, ModelBandStaysWithinItsBoundAndIsNeverNegative) {
  const int states = (std::string(TypeParam::name) == "lwr4" ? 20000 : 5000) / kScale;
  const auto r = test::check_fixed<TypeParam>(test::shipped_robot(TypeParam::name), states, 4, test::kBandFunctions);
  for (const auto& f : r) {
    EXPECT_LE(f.worst_ratio, 1.0) << f.name << ": measured " << f.worst_error << " against bound " << f.bound_at_worst;
    EXPECT_FALSE(f.saturated) << f.name;
    EXPECT_GT(f.worst_error, 0.0) << f.name << ": no error measured at all (a check that cannot fail?)";
    EXPECT_GE(f.min_fixed, 0.0) << f.name;
    EXPECT_GE(f.min_double, 0.0) << f.name;
    EXPECT_GT(f.max_bound, 0.0) << f.name;
  }
}

// The detector calls observer_and_model_terms_fx when the model-based family is on: the
// same graph nodes as observer_terms_fx, inverse_dynamics_fx and model_band_fx (hash-consed),
// so the same formats and the same bits, and its double twin the same values; with that,
// every bound check of the three holds for it.
TYPED_TEST(FixedModelBand, OnePassFunctionEqualsTheThreeItStandsForBitForBit) {
  const auto robot = test::shipped_robot(TypeParam::name);
  std::mt19937_64 rng(21);
  test::State x = test::zero_state(TypeParam::n);
  double magnitude = 0;
  for (int s = 0; s < 2000 / kScale; ++s) {
    for (int i = 0; i < TypeParam::n; ++i) {
      const auto& l = robot.joints[static_cast<std::size_t>(i)].limits;
      const auto k = static_cast<std::size_t>(i);
      x.q[k] = std::uniform_real_distribution<double>(l.position_min, l.position_max)(rng);
      x.qd[k] = std::uniform_real_distribution<double>(-l.velocity, l.velocity)(rng);
      x.qdd[k] = std::uniform_real_distribution<double>(-l.acceleration, l.acceleration)(rng);
    }
    ASSERT_EQ(TypeParam::one_pass_differences(x, magnitude), 0) << "state " << s;
  }
  EXPECT_GT(magnitude, 0.0);  // the outputs compared are not all zero
}

TEST(FixedModelLwr, ProvenBoundsMeetTheRequiredAccuracy) {
  // Issue 3: at most 1e-3 N m on every torque-like output, 1e-4 N m s on the momentum.
  namespace B = generated::lwr4::fx_bounds;
  namespace G = generated::lwr4;
  auto worst = [](const auto& bounds, std::size_t from, std::size_t to) {
    double w = 0;
    for (std::size_t k = from; k < to; ++k) w = std::max(w, bounds[k]);
    return w;
  };
  EXPECT_LE(worst(B::k_momentum_bound, 0, 7), 1e-4);
  EXPECT_LE(worst(B::k_coriolis_transpose_qd_bound, 0, 7), 1e-3);
  EXPECT_LE(worst(B::k_gravity_bound, 0, 7), 1e-3);
  EXPECT_LE(worst(B::k_inverse_dynamics_bound, 0, 7), 1e-3);
  EXPECT_LE(worst(B::k_observer_terms_bound, 0, 7), 1e-4);   // its p
  EXPECT_LE(worst(B::k_observer_terms_bound, 7, 21), 1e-3);  // its C'qd and g
  EXPECT_LE(worst(B::k_model_band_bound, 0, 7), 1e-3);       // B_c (eq. 3.36), N m
  // Regressor-times-parameter products: sum_j bound_ij |theta_b,j| per joint.
  for (int i = 0; i < 7; ++i) {
    double yb = 0, yc = 0;
    for (int k = 0; k < G::kNumBaseParameters; ++k) {
      yb += B::k_base_regressor_bound[i * G::kNumBaseParameters + k] * std::abs(G::kBaseParameters[k]);
      yc += B::k_coriolis_transpose_regressor_bound[i * G::kNumBaseParameters + k] * std::abs(G::kBaseParameters[k]);
    }
    EXPECT_LE(yb, 1e-3) << "Y_b theta_b, joint " << i;
    EXPECT_LE(yc, 1e-3) << "Y_C' theta_b, joint " << i;
  }
}

TYPED_TEST(FixedModel, RangeCornersStayWithinTheirBounds) {
  const auto r = test::check_fixed_corners<TypeParam>(test::shipped_robot(TypeParam::name));
  for (const auto& f : r) {
    EXPECT_LE(f.worst_ratio, 1.0) << f.name << ": measured " << f.worst_error << " against bound " << f.bound_at_worst;
    EXPECT_FALSE(f.saturated) << f.name;
  }
}

TYPED_TEST(FixedModel, StatesOutsideTheDeclaredRangesRaiseTheFlag) {
  const auto robot = test::shipped_robot(TypeParam::name);
  const int n = TypeParam::n;
  // Each input moved out of its range from a state inside them all: the positions at the
  // middle of their ranges (q = 0 is outside the Panda's joint 4 range, [-3.07, -0.07] rad).
  test::State inside = test::zero_state(n);
  for (int i = 0; i < n; ++i) {
    const auto& l = robot.joints[static_cast<std::size_t>(i)].limits;
    inside.q[static_cast<std::size_t>(i)] = 0.5 * (l.position_min + l.position_max);
  }
  for (int i = 0; i < n; ++i) {
    for (int which = 0; which < 3; ++which) {
      test::State x = inside;
      const auto& l = robot.joints[static_cast<std::size_t>(i)].limits;
      if (which == 0) x.q[static_cast<std::size_t>(i)] = l.position_max + 0.01;
      if (which == 1) x.qd[static_cast<std::size_t>(i)] = -l.velocity * 1.01;
      if (which == 2) x.qdd[static_cast<std::size_t>(i)] = l.acceleration * 1.01;
      EXPECT_TRUE(test::inverse_dynamics_flags<TypeParam>(x)) << "joint " << i << " input " << which;
    }
  }
  EXPECT_FALSE(test::inverse_dynamics_flags<TypeParam>(inside));
}
