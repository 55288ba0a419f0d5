// The expression graph: folding, sharing, evaluation, differentiation, substitution.
#include <gtest/gtest.h>

#include <cmath>

#include "tauguard/codegen/expr/calculus.hpp"
#include "tauguard/codegen/expr/evaluate.hpp"
#include "tauguard/codegen/expr/graph.hpp"

using namespace tauguard::expr;

TEST(ExprGraph, FoldsIdentitiesAndConstants) {
  Graph g;
  const Ex x = g.var(0);
  EXPECT_TRUE((x * g.zero()).is_zero());
  EXPECT_EQ((x * g.one()).id(), x.id());
  EXPECT_EQ((g.zero() + x).id(), x.id());
  EXPECT_EQ((-(-x)).id(), x.id());
  EXPECT_EQ((x - x).id(), g.zero().id());
  EXPECT_DOUBLE_EQ((g.constant(2) * g.constant(3)).const_value(), 6.0);
  EXPECT_EQ((g.constant(-1) * x).id(), (-x).id());
  EXPECT_EQ((g.constant(2) * (g.constant(3) * x)).id(), (g.constant(6) * x).id());
}

TEST(ExprGraph, SharesStructurallyEqualNodes) {
  Graph g;
  const Ex a = g.var(0), b = g.var(1);
  const int before = g.size();
  const Ex s1 = a * b + g.sin_of(2);
  const int after_first = g.size();
  const Ex s2 = b * a + g.sin_of(2);  // commuted operands: the same nodes
  EXPECT_EQ(s1.id(), s2.id());
  EXPECT_EQ(g.size(), after_first);
  EXPECT_GT(after_first, before);
  EXPECT_EQ((a * (-b)).id(), (-(a * b)).id());
}

TEST(ExprGraph, EvaluatesWithSinCosOfInputs) {
  Graph g;
  const Ex e = g.sin_of(0) * g.var(1) - g.cos_of(0) + g.constant(0.5);
  Evaluator ev(g, {e});
  const double x[] = {0.3, 2.0};
  EXPECT_NEAR(ev.run(x)[0], std::sin(0.3) * 2.0 - std::cos(0.3) + 0.5, 1e-15);
}

TEST(ExprCalculus, ForwardAndReverseDerivativesMatchFiniteDifferences) {
  Graph g;
  const Ex q0 = g.var(0), q1 = g.var(1);
  // f = sin(x0) * cos(x1) * x2 + x2^2 * x0, with x0, x1 entering as trig and x2 plain.
  const Ex x2 = g.var(2);
  const Ex f = g.sin_of(0) * g.cos_of(1) * x2 + x2 * x2 * g.cos_of(0);
  (void)q0;
  (void)q1;
  const auto grad = gradient(g, f, {0, 1, 2});
  const auto d0 = directional_derivative(g, {f}, {{0, g.one()}});
  Evaluator ev(g, {f, grad[0], grad[1], grad[2], d0[0]});
  const double x[] = {0.7, -0.4, 1.3};
  const auto v = ev.run(x);
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
    xp[k] += h;
    xm[k] -= h;
    Evaluator e1(g, {f});
    const double fd = (e1.run(xp)[0] - e1.run(xm)[0]) / (2 * h);
    EXPECT_NEAR(v[static_cast<std::size_t>(1 + k)], fd, 1e-8) << "input " << k;
  }
  EXPECT_NEAR(v[4], v[1], 1e-14);  // forward mode along e0 equals the gradient's entry
}

TEST(ExprCalculus, SubstitutionFoldsWhatBecomesConstant) {
  Graph g;
  const Ex s = g.var(5), t = g.var(6);
  const Ex y = s * s * g.sin_of(0) + s * t * g.cos_of(0) + t * t;
  auto d = directional_derivative(g, {y}, {{5, g.one()}});
  d = directional_derivative(g, d, {{6, g.one()}});
  d = substitute(g, d, {{5, g.zero()}, {6, g.zero()}});
  EXPECT_EQ(d[0].id(), g.cos_of(0).id());  // d2/(ds dt) of the bilinear term, exactly
}
