// The absolute value |x|, end to end: fx::abs_dyn of the runtime edge by edge, and the
// graph's Abs node through folding, evaluation, double and fixed emission, derivatives,
// range analysis, error propagation and the plan interpreter.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "tauguard/codegen/emit/cpp_function.hpp"
#include "tauguard/codegen/emit/fixed_function.hpp"
#include "tauguard/codegen/expr/calculus.hpp"
#include "tauguard/codegen/expr/evaluate.hpp"
#include "tauguard/codegen/expr/graph.hpp"
#include "tauguard/codegen/fixed/fixed_eval.hpp"
#include "tauguard/codegen/fixed/fixed_plan.hpp"
#include "tauguard/firmware/fixed/q_format.hpp"
#include "tauguard/codegen/fixed/range_analysis.hpp"

using namespace tauguard;
using expr::Ex;
using expr::Graph;

// ---- firmware/fixed/q_format.hpp: abs_dyn and its wrappers ----

TEST(FxAbs, SameFormatIsExactAndRaisesNothing) {
  fx::Status st;
  EXPECT_EQ(fx::abs_dyn(0, 20, 20, st), 0);
  EXPECT_EQ(fx::abs_dyn(1, 20, 20, st), 1);
  EXPECT_EQ(fx::abs_dyn(-1, 20, 20, st), 1);
  EXPECT_EQ(fx::abs_dyn(123456789, 7, 7, st), 123456789);
  EXPECT_EQ(fx::abs_dyn(-123456789, 7, 7, st), 123456789);
  EXPECT_EQ(fx::abs_dyn(INT32_MAX, 30, 30, st), INT32_MAX);
  EXPECT_EQ(fx::abs_dyn(-INT32_MAX, 30, 30, st), INT32_MAX);  // INT32_MIN + 1
  EXPECT_FALSE(st.saturated);
}

TEST(FxAbs, Int32MinSaturatesToInt32MaxAndRaisesTheFlag) {
  fx::Status st;
  EXPECT_EQ(fx::abs_dyn(INT32_MIN, 30, 30, st), INT32_MAX);
  EXPECT_TRUE(st.saturated);
  // The flag is sticky: a later exact operation does not clear it.
  EXPECT_EQ(fx::abs_dyn(-5, 30, 30, st), 5);
  EXPECT_TRUE(st.saturated);
}

TEST(FxAbs, FormatChangesRoundHalvesAwayFromZeroAndSaturate) {
  fx::Status st;
  // Q1 -> Q0: |-1.5| = 1.5 rounds to 2, |-2.5| to 3, |-1.0| stays 1 (exact).
  EXPECT_EQ(fx::abs_dyn(-3, 1, 0, st), 2);
  EXPECT_EQ(fx::abs_dyn(-5, 1, 0, st), 3);
  EXPECT_EQ(fx::abs_dyn(-2, 1, 0, st), 1);
  EXPECT_EQ(fx::abs_dyn(3, 1, 0, st), 2);  // symmetric: the same as the negative
  // Q10 -> Q12: exact widening.
  EXPECT_EQ(fx::abs_dyn(-1000, 10, 12, st), 4000);
  EXPECT_FALSE(st.saturated);
  // Widening a value that no longer fits int32 saturates.
  EXPECT_EQ(fx::abs_dyn(-(1 << 30), 0, 2, st), INT32_MAX);
  EXPECT_TRUE(st.saturated);
  // INT32_MIN halved into a coarser format is representable: 2^31 / 2 = 2^30, but the
  // intermediate |INT32_MIN| already saturated (documented: the flag is raised).
  fx::Status st2;
  EXPECT_EQ(fx::abs_dyn(INT32_MIN, 31, 30, st2), (INT32_MAX >> 1) + 1);
  EXPECT_TRUE(st2.saturated);
}

TEST(FxAbs, EqualsTheRescaledMagnitudeForRandomValuesAndFormats) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::int32_t> value(INT32_MIN + 1, INT32_MAX);
  std::uniform_int_distribution<int> shift(-8, 8);
  for (int s = 0; s < 100000; ++s) {
    const std::int32_t a = value(rng);
    const int fa = 16, fo = fa + shift(rng);
    fx::Status st_abs, st_ref;
    const std::int32_t got = fx::abs_dyn(a, fa, fo, st_abs);
    const std::int32_t ref = fx::rescale_dyn(a < 0 ? -a : a, fa, fo, st_ref);
    ASSERT_EQ(got, ref) << a << " Q" << fa << " -> Q" << fo;
    ASSERT_EQ(st_abs.saturated, st_ref.saturated);
    fx::Status st_neg;
    ASSERT_EQ(fx::abs_dyn(-a, fa, fo, st_neg), got);  // |-a| = |a|
  }
}

TEST(FxAbs, TemplateAndTypedWrappersMatchTheDynamicForm) {
  fx::Status st;
  constexpr std::int32_t folded = [] {
    fx::Status s;
    return fx::abs<4, 6>(-100, s);  // usable in constant expressions: |-100/64| in Q4 = 25
  }();
  EXPECT_EQ(folded, 25);
  EXPECT_EQ((fx::abs<28, 30>(-1073741824, st)), fx::abs_dyn(-1073741824, 30, 28, st));
  const fx::Q<20> x{-3 << 20};
  const fx::Q<18> y = fx::operator_abs<18>(x, st);
  EXPECT_EQ(y.raw, 3 << 18);
  EXPECT_FALSE(st.saturated);
}

// ---- the graph's Abs node ----

TEST(ExprAbs, Folds) {
  Graph g;
  const Ex x = g.var(0), y = g.var(1);
  EXPECT_DOUBLE_EQ(expr::abs(g.constant(-2.5)).const_value(), 2.5);
  EXPECT_DOUBLE_EQ(expr::abs(g.constant(4.0)).const_value(), 4.0);
  const Ex ax = expr::abs(x);
  EXPECT_EQ(g.node(ax.id()).op, expr::Op::Abs);
  EXPECT_EQ(expr::abs(ax).id(), ax.id());      // ||x|| = |x|
  EXPECT_EQ(expr::abs(-x).id(), ax.id());      // |-x| = |x|
  EXPECT_EQ(expr::abs(y - x).id(), expr::abs(-(x - y)).id());
  EXPECT_EQ(expr::abs(g.constant(3) * x).id(), (g.constant(3) * ax).id());   // |3x| = 3|x|
  EXPECT_EQ(expr::abs(g.constant(-3) * x).id(), (g.constant(3) * ax).id());  // |-3x| = 3|x|
  EXPECT_EQ(expr::abs(x * x).id(), (x * x).id());                           // a square
  EXPECT_NE(expr::abs(x * y).id(), (x * y).id());
}

TEST(ExprAbs, EvaluatesAndPrintsAndCounts) {
  Graph g;
  const Ex x = g.var(3);  // input 3 of a 3-joint function: qd[0]
  const Ex e = expr::abs(x - g.constant(1.5)) * g.constant(2);
  expr::Evaluator ev(g, {e});
  const double in[] = {0, 0, 0, -0.5};
  EXPECT_DOUBLE_EQ(ev.run(in)[0], 4.0);
  const emit::OpCount c = emit::count_ops(g, {e});
  EXPECT_EQ(c.abs, 1);
  EXPECT_EQ(c.total(), 3);
  EXPECT_EQ(c.text(), "1 add, 1 mul, 0 neg, 0 sin, 0 cos, 1 abs");
  EXPECT_EQ(emit::count_ops(g, {x * x}).text(), "0 add, 1 mul, 0 neg, 0 sin, 0 cos");  // no abs: unchanged text
  emit::FunctionSpec f{"f", {}, true, false, "out", {e}};
  const std::string code = emit::definition(g, f, 3);
  EXPECT_NE(code.find("std::fabs((qd[0] - 1.5))"), std::string::npos) << code;
}

TEST(ExprAbs, DerivativesAreRefusedSubstitutionWorks) {
  Graph g;
  const Ex x = g.var(0), y = g.var(1);
  const Ex e = expr::abs(x * y) + x;
  try {
    (void)expr::directional_derivative(g, {e}, {{0, g.one()}});
    FAIL() << "forward mode through |x| did not throw";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("|x|"), std::string::npos) << err.what();
  }
  EXPECT_THROW((void)expr::gradient(g, e, {0, 1}), std::invalid_argument);
  // A function without |x| still differentiates in the same graph.
  EXPECT_EQ(expr::directional_derivative(g, {x * y}, {{0, g.one()}})[0].id(), y.id());
  const auto s = expr::substitute(g, {e}, {{0, g.constant(-2)}, {1, g.constant(3)}});
  ASSERT_TRUE(s[0].is_const());
  EXPECT_DOUBLE_EQ(s[0].const_value(), 4.0);  // |-6| - 2
}

TEST(ExprAbs, RangesReflectTheNegativePart) {
  Graph g;
  const Ex x = g.var(0);
  const Ex a = expr::abs(x);
  auto range = [&](double lo, double hi) { return fixed::analyse_ranges(g, {a}, {{0, {lo, hi}}})[static_cast<std::size_t>(a.id())]; };
  auto r = range(-3, 2);
  EXPECT_EQ(r.lo, 0.0);
  EXPECT_EQ(r.hi, 3.0);
  r = range(1, 2);
  EXPECT_EQ(r.lo, 1.0);
  EXPECT_EQ(r.hi, 2.0);
  r = range(-5, -1);
  EXPECT_EQ(r.lo, 1.0);
  EXPECT_EQ(r.hi, 5.0);
  r = range(-1, 4);
  EXPECT_EQ(r.lo, 0.0);
  EXPECT_EQ(r.hi, 4.0);
}

TEST(ExprAbs, ErrorPassesThroughAndTheInterpreterAndEmitterAgree) {
  // f = |qd0 - qd1| * 0.3 over a 2-joint state: inputs 2 and 3 are qd.
  Graph g;
  const Ex d = g.var(2) - g.var(3);
  const Ex a = expr::abs(d);
  const Ex f = g.constant(0.3) * a;
  const std::map<int, fixed::Interval> ranges = {{0, {-1, 1}}, {1, {-1, 1}}, {2, {-2, 2}}, {3, {-2, 2}},
                                                 {4, {-1, 1}}, {5, {-1, 1}}};
  // The formats the interpreter derives from the declared ranges below: [-2, 2] -> Q28.
  const std::map<int, int> fracs = {{2, 28}, {3, 28}};
  const auto plan = fixed::plan_fixed(g, {f}, ranges, fracs);
  const auto& pd = plan.nodes[static_cast<std::size_t>(d.id())];
  const auto& pa = plan.nodes[static_cast<std::size_t>(a.id())];
  EXPECT_EQ(pa.frac, pd.frac);
  EXPECT_EQ(pa.error, pd.error);  // ||x~| - |x|| <= |x~ - x|
  EXPECT_GT(pa.error, 0.0);
  EXPECT_EQ(pa.range.lo, 0.0);
  EXPECT_DOUBLE_EQ(pa.range.hi, pd.range.magnitude());

  const std::vector<fixed::Interval> declared = {{-1, 1}, {-1, 1}, {-2, 2}, {-2, 2}, {-1, 1}, {-1, 1}};
  fixed::FixedEvaluator ev(g, plan, {f}, declared, 2);
  const double qd0 = -1.25, qd1 = 0.5;  // |qd0 - qd1| * 0.3 = 0.525
  const std::vector<std::int32_t> raw = {0, 0, static_cast<std::int32_t>(std::ldexp(qd0, 28)),
                                         static_cast<std::int32_t>(std::ldexp(qd1, 28)), 0, 0};
  fx::Status st;
  const auto out = ev.run(raw, st);
  EXPECT_FALSE(st.saturated);
  const double value = std::ldexp(static_cast<double>(out[0]), -ev.output_frac(0));
  EXPECT_NEAR(value, 0.525, plan.nodes[static_cast<std::size_t>(f.id())].error);
  EXPECT_GT(out[0], 0);

  emit::FixedFunctionSpec spec{"f_fx", true, false, {f}};
  emit::FixedOpCount ops;
  const std::string code = emit::fixed_definition(g, plan, spec, 2, declared, ops);
  EXPECT_EQ(ops.abs, 1);
  EXPECT_NE(code.find("fx::proven::abs<" + std::to_string(pa.frac) + ", " + std::to_string(pd.frac) + ">("), std::string::npos)
      << code;
  EXPECT_NE(ops.text().find("1 abs"), std::string::npos);
}
