// The fixed-point plan through its interpreter: bit for bit the compiled code of a shipped
// robot, and, for the random arms of the model tests (whose code is not compiled in), the
// same checks as the shipped robots: measured error within the proven bound, no saturation
// inside the declared ranges, the flag outside them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/codegen/emit/fixed_model_files.hpp"
#include "tauguard/codegen/fixed/fixed_eval.hpp"
#include "puma560/puma560_model.hpp"
#include "puma560/puma560_model_fx.hpp"
#include "support/model_eval.hpp"
#include "support/random_arm.hpp"
#include "support/robots.hpp"

using namespace tauguard;

namespace {

struct Planned {
  fixed::FixedPlan plan;
  std::unique_ptr<fixed::FixedEvaluator> eval;
  const dynamics::ModelFunction* function;
};

std::vector<Planned> plan_all(const dynamics::DerivedModel& m) {
  const auto inputs = emit::fixed_input_ranges(m.robot);
  const auto declared = emit::declared_input_ranges(m.robot);
  const int n = m.robot.dof();
  std::map<int, int> input_frac;
  for (int v = n; v < 3 * n; ++v) input_frac[v] = fixed::frac_for(declared[static_cast<std::size_t>(v)].magnitude());
  std::vector<Planned> out;
  for (const auto& f : m.functions) {
    if (f.name == "coriolis_matrix") continue;
    Planned p;
    p.plan = fixed::plan_fixed(*m.graph, f.outputs, inputs, input_frac);
    p.function = &f;
    out.push_back(std::move(p));
  }
  for (auto& p : out) p.eval = std::make_unique<fixed::FixedEvaluator>(*m.graph, p.plan, p.function->outputs, declared, n);
  return out;
}

std::vector<std::int32_t> raw_state(const robot::RobotDescription& r, const std::vector<double>& x) {
  const int n = r.dof();
  const auto declared = emit::declared_input_ranges(r);
  std::vector<std::int32_t> raw(x.size());
  for (int v = 0; v < 3 * n; ++v) {
    const int f = v < n ? fixed::kAngleFrac : fixed::frac_for(declared[static_cast<std::size_t>(v)].magnitude());
    raw[static_cast<std::size_t>(v)] = static_cast<std::int32_t>(std::llround(std::ldexp(x[static_cast<std::size_t>(v)], f)));
  }
  return raw;
}

class FixedPlanRandomArms : public ::testing::TestWithParam<int> {};

}  // namespace

// A node whose range lies below the finest format (Q62): the product of two near-zero
// terms, as a published URDF's 2e-11 m offsets or cos(1.5708) = -3.7e-6 make them. Its error
// bound (a unit of Q62 and more) exceeds its range, which the plan once refused (tauguard-gen
// exited 3 on a 6-joint cobot's URDF); it must plan, fit and keep its bound.
TEST(FixedPlan, ANodeWithARangeBelowItsErrorBoundIsPlannedAndKeepsItsBound) {
  expr::Graph g;
  const expr::Ex qd = g.var(1), qdd = g.var(2);
  const expr::Ex tiny = (g.constant(2e-11) * qd) * (g.constant(3e-11) * qdd);
  const expr::Ex sum = tiny + qd;
  const std::vector<fixed::Interval> declared = {{-1, 1}, {-2, 2}, {-3, 3}};
  std::map<int, fixed::Interval> inputs;
  std::map<int, int> input_frac;
  for (int v = 0; v < 3; ++v) inputs[v] = declared[static_cast<std::size_t>(v)];
  for (int v = 1; v < 3; ++v) input_frac[v] = fixed::frac_for(declared[static_cast<std::size_t>(v)].magnitude());
  const fixed::FixedPlan plan = fixed::plan_fixed(g, {tiny, sum}, inputs, input_frac);
  const fixed::NodePlan& t = plan.nodes[static_cast<std::size_t>(tiny.id())];
  EXPECT_NEAR(t.range.magnitude(), 2e-11 * 2 * 3e-11 * 3, 1e-30);
  EXPECT_EQ(t.frac, fixed::kMaxFrac);
  EXPECT_GT(t.error, t.range.magnitude());  // the case the old check (e < R) refused
  const fixed::FixedEvaluator eval(g, plan, {tiny, sum}, declared, 1);
  std::mt19937_64 rng(11);
  for (int s = 0; s < 200; ++s) {
    const double x1 = std::uniform_real_distribution<double>(-2, 2)(rng);
    const double x2 = std::uniform_real_distribution<double>(-3, 3)(rng);
    const std::vector<std::int32_t> raw = {0, static_cast<std::int32_t>(std::llround(std::ldexp(x1, input_frac[1]))),
                                           static_cast<std::int32_t>(std::llround(std::ldexp(x2, input_frac[2])))};
    fx::Status st;
    const auto v = eval.run(raw, st);
    ASSERT_FALSE(st.saturated);
    const double exact[2] = {2e-11 * x1 * 3e-11 * x2, 2e-11 * x1 * 3e-11 * x2 + x1};
    const expr::Ex outs[2] = {tiny, sum};
    for (int k = 0; k < 2; ++k) {
      const double got = std::ldexp(static_cast<double>(v[static_cast<std::size_t>(k)]), -eval.output_frac(static_cast<std::size_t>(k)));
      EXPECT_LE(std::abs(got - exact[k]), plan.nodes[static_cast<std::size_t>(outs[k].id())].error) << "output " << k;
    }
  }
}

TEST(FixedPlan, InterpreterIsBitExactWithTheCompiledCode) {
  const auto m = dynamics::derive(test::shipped_robot("puma560"));
  const auto planned = plan_all(m);
  std::mt19937_64 rng(3);
  for (int s = 0; s < 200; ++s) {
    std::vector<double> x(18);
    for (int i = 0; i < 6; ++i) {
      const auto& l = m.robot.joints[static_cast<std::size_t>(i)].limits;
      x[static_cast<std::size_t>(i)] = std::uniform_real_distribution<double>(l.position_min, l.position_max)(rng);
      x[static_cast<std::size_t>(6 + i)] = std::uniform_real_distribution<double>(-l.velocity, l.velocity)(rng);
      x[static_cast<std::size_t>(12 + i)] = std::uniform_real_distribution<double>(-l.acceleration, l.acceleration)(rng);
    }
    const auto raw = raw_state(m.robot, x);
    std::int32_t q[6], qd[6], qdd[6];
    for (int i = 0; i < 6; ++i) {
      q[i] = raw[static_cast<std::size_t>(i)];
      qd[i] = raw[static_cast<std::size_t>(6 + i)];
      qdd[i] = raw[static_cast<std::size_t>(12 + i)];
    }
    fx::Status st_c, st_i;
    std::int32_t tau[6];
    generated::puma560::inverse_dynamics_fx(q, qd, qdd, tau, st_c);
    std::int32_t pieces[generated::puma560::kNumPieceEntries];
    generated::puma560::regressor_pieces_fx(q, pieces, st_c);
    for (const auto& p : planned) {
      if (p.function->name == "inverse_dynamics") {
        const auto v = p.eval->run(raw, st_i);
        for (int i = 0; i < 6; ++i) ASSERT_EQ(v[static_cast<std::size_t>(i)], tau[i]);
      }
      if (p.function->name == "regressor_pieces") {
        const auto v = p.eval->run(raw, st_i);
        for (std::size_t e = 0; e < v.size(); ++e) ASSERT_EQ(v[e], pieces[e]) << e;
      }
    }
    EXPECT_FALSE(st_c.saturated);
    EXPECT_FALSE(st_i.saturated);
  }
}

TEST_P(FixedPlanRandomArms, ErrorsStayWithinProvenBoundsAndOutOfRangeRaisesTheFlag) {
  const int dof = GetParam();
  std::mt19937_64 arm_rng(1000ull * static_cast<unsigned long long>(dof) + 1);
  const auto m = dynamics::derive(test::random_arm(dof, arm_rng));
  const auto planned = plan_all(m);
  test::ModelEval dbl(m);
  std::mt19937_64 rng(5);
  const int n = dof;
  double worst_ratio = 0;
  for (int s = 0; s < 300; ++s) {
    std::vector<double> x(static_cast<std::size_t>(3 * n));
    for (int i = 0; i < n; ++i) {
      const auto& l = m.robot.joints[static_cast<std::size_t>(i)].limits;
      const bool corner = s % 3 == 0;
      auto pick = [&](double lo, double hi) {
        return corner ? (rng() & 1 ? hi : lo) : std::uniform_real_distribution<double>(lo, hi)(rng);
      };
      x[static_cast<std::size_t>(i)] = pick(l.position_min, l.position_max);
      x[static_cast<std::size_t>(n + i)] = pick(-l.velocity, l.velocity);
      x[static_cast<std::size_t>(2 * n + i)] = pick(-l.acceleration, l.acceleration);
    }
    const auto raw = raw_state(m.robot, x);
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
    const Eigen::VectorXd qd = Eigen::Map<const Eigen::VectorXd>(x.data() + n, n);
    const Eigen::VectorXd qdd = Eigen::Map<const Eigen::VectorXd>(x.data() + 2 * n, n);
    for (const auto& p : planned) {
      fx::Status st;
      const auto v = p.eval->run(raw, st);
      ASSERT_FALSE(st.saturated) << p.function->name;
      const Eigen::VectorXd d = dbl(p.function->name, q, qd, qdd);
      for (std::size_t k = 0; k < v.size(); ++k) {
        const double fxv = std::ldexp(static_cast<double>(v[k]), -p.eval->output_frac(k));
        const double bound = p.plan.nodes[static_cast<std::size_t>(p.function->outputs[k].id())].error;
        const double excess = std::max(0.0, std::abs(fxv - d(static_cast<Eigen::Index>(k))) - 1e-12 * (1 + std::abs(d(static_cast<Eigen::Index>(k)))));
        ASSERT_LE(excess, bound) << p.function->name << " output " << k;
        if (bound > 0) worst_ratio = std::max(worst_ratio, excess / bound);
      }
    }
  }
  EXPECT_GT(worst_ratio, 0.0);  // errors were measured, not all zero
  // One input outside its range raises the flag.
  std::vector<double> x(static_cast<std::size_t>(3 * n), 0.0);
  x[static_cast<std::size_t>(n)] = m.robot.joints[0].limits.velocity * 1.05;
  fx::Status st;
  (void)planned.front().eval->run(raw_state(m.robot, x), st);
  EXPECT_TRUE(st.saturated);
}

INSTANTIATE_TEST_SUITE_P(TwoToEightJoints, FixedPlanRandomArms, ::testing::Range(2, 9));
