#include "tauguard/codegen/fixed/range_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace tauguard::fixed {
namespace {

using expr::Graph;
using expr::Node;
using expr::Op;

// Outward rounding: one ulp down and up (each operation below is one IEEE rounding).
double down(double v) { return std::nextafter(v, -INFINITY); }
double up(double v) { return std::nextafter(v, INFINITY); }

Interval hull(double a, double b, double c, double d) {
  return {down(std::min({a, b, c, d})), up(std::max({a, b, c, d}))};
}

struct TrigFactor {
  double scale;
  Op kind;  // Sin or Cos
  int var;
  int rest;  // node id of the other factor
};

// node = scale * trig(var) * rest, when it has that form.
std::optional<TrigFactor> trig_factor(const Graph& g, int id) {
  const Node& n = g.node(id);
  auto is_trig = [&](int c) { return g.node(c).op == Op::Sin || g.node(c).op == Op::Cos; };
  if (n.op == Op::Mul) {
    if (is_trig(n.a)) return TrigFactor{1.0, g.node(n.a).op, g.node(n.a).var, n.b};
    if (is_trig(n.b)) return TrigFactor{1.0, g.node(n.b).op, g.node(n.b).var, n.a};
    if (g.node(n.a).op == Op::Const) {
      if (auto t = trig_factor(g, n.b)) return TrigFactor{g.node(n.a).value * t->scale, t->kind, t->var, t->rest};
    }
  }
  if (n.op == Op::Neg) {
    if (auto t = trig_factor(g, n.a)) return TrigFactor{-t->scale, t->kind, t->var, t->rest};
  }
  return std::nullopt;
}

}  // namespace

double Interval::magnitude() const { return std::max(std::abs(lo), std::abs(hi)); }

Interval sin_range(Interval x) {
  if (x.hi - x.lo >= 2 * std::numbers::pi) return {-1, 1};
  double lo = std::min(std::sin(x.lo), std::sin(x.hi));
  double hi = std::max(std::sin(x.lo), std::sin(x.hi));
  // Extrema at pi/2 + k pi inside the interval.
  const double first = std::ceil((x.lo - std::numbers::pi / 2) / std::numbers::pi);
  for (double k = first; std::numbers::pi / 2 + k * std::numbers::pi <= x.hi; k += 1) {
    const double v = std::fmod(std::abs(k), 2.0) == 0 ? 1.0 : -1.0;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // libm's sin is within an ulp; widen by a few and keep inside [-1, 1].
  return {std::max(-1.0, lo - 4e-16), std::min(1.0, hi + 4e-16)};
}

Interval cos_range(Interval x) { return sin_range({x.lo + std::numbers::pi / 2, x.hi + std::numbers::pi / 2}); }

std::vector<Interval> analyse_ranges(const Graph& g, const std::vector<expr::Ex>& outputs,
                                     const std::map<int, Interval>& inputs) {
  const auto mark = expr::reachable(g, outputs);
  std::vector<Interval> r(static_cast<std::size_t>(g.size()));
  auto input = [&](int var) {
    auto it = inputs.find(var);
    if (it == inputs.end()) throw std::invalid_argument("range analysis: no declared range for input " + std::to_string(var));
    return it->second;
  };
  auto R = [&r](int id) -> const Interval& { return r[static_cast<std::size_t>(id)]; };
  for (int id = 0; id < g.size(); ++id) {
    if (!mark[static_cast<std::size_t>(id)]) continue;
    const Node& n = g.node(id);
    Interval v;
    switch (n.op) {
      case Op::Const: v = {n.value, n.value}; break;
      case Op::Var: v = input(n.var); break;
      case Op::Sin: v = sin_range(input(n.var)); break;
      case Op::Cos: v = cos_range(input(n.var)); break;
      case Op::Neg: v = {-R(n.a).hi, -R(n.a).lo}; break;
      case Op::Abs: {
        // Exact (no rounding): |x| over [lo, hi] only reflects the negative part.
        const Interval& a = R(n.a);
        if (a.lo >= 0) {
          v = a;
        } else if (a.hi <= 0) {
          v = {-a.hi, -a.lo};
        } else {
          v = {0.0, std::max(-a.lo, a.hi)};
        }
        break;
      }
      case Op::Add: v = {down(R(n.a).lo + R(n.b).lo), up(R(n.a).hi + R(n.b).hi)}; break;
      case Op::Sub: v = {down(R(n.a).lo - R(n.b).hi), up(R(n.a).hi - R(n.b).lo)}; break;
      case Op::Mul: {
        const Interval& a = R(n.a);
        const Interval& b = R(n.b);
        v = hull(a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi);
        if (n.a == n.b) v.lo = std::max(v.lo, 0.0);  // a square
        break;
      }
    }
    if (n.op == Op::Add || n.op == Op::Sub) {
      const auto ta = trig_factor(g, n.a), tb = trig_factor(g, n.b);
      if (ta && tb && ta->var == tb->var && ta->kind != tb->kind) {
        const double xa = std::abs(ta->scale) * R(ta->rest).magnitude();
        const double xb = std::abs(tb->scale) * R(tb->rest).magnitude();
        const double bound = up(up(std::sqrt(up(xa * xa + xb * xb))) * (1 + 1e-15));
        v.lo = std::max(v.lo, -bound);
        v.hi = std::min(v.hi, bound);
      }
    }
    r[static_cast<std::size_t>(id)] = v;
  }
  return r;
}

}  // namespace tauguard::fixed
