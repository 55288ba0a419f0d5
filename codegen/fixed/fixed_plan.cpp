#include "tauguard/codegen/fixed/fixed_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace tauguard::fixed {

using expr::Node;
using expr::Op;

int frac_for(double magnitude) {
  if (!(magnitude > 0)) return kMaxFrac;  // an exact zero: any format holds it
  int e = 0;
  std::frexp(magnitude, &e);  // magnitude = m 2^e, m in [0.5, 1): ceil(log2) <= e
  return std::clamp(30 - e, kMinFrac, kMaxFrac);
}

namespace {

double half_ulp(int frac) { return std::ldexp(1.0, -(frac + 1)); }
// A computed value's store truncates (fx::proven::, floor): off by less than one unit.
double ulp(int frac) { return std::ldexp(1.0, -frac); }

// Upward-rounded sums and products, so that the bound stays a bound in floating point.
double up(double v) { return std::nextafter(v, INFINITY); }

}  // namespace

FixedPlan plan_fixed(const expr::Graph& g, const std::vector<expr::Ex>& outputs, const std::map<int, Interval>& inputs,
                     const std::map<int, int>& input_frac) {
  FixedPlan plan;
  plan.used = expr::reachable(g, outputs);
  const auto ranges = analyse_ranges(g, outputs, inputs);
  plan.nodes.resize(static_cast<std::size_t>(g.size()));
  auto P = [&plan](int id) -> NodePlan& { return plan.nodes[static_cast<std::size_t>(id)]; };
  for (int id = 0; id < g.size(); ++id) {
    if (!plan.used[static_cast<std::size_t>(id)]) continue;
    const Node& n = g.node(id);
    NodePlan& p = P(id);
    p.range = ranges[static_cast<std::size_t>(id)];
    const double R = p.range.magnitude();
    p.frac = frac_for(R);
    if (std::ldexp(R, p.frac) >= std::ldexp(1.0, 30)) {
      // frac_for clamps at kMinFrac: a range this large has no format with the headroom
      // that the generated code's unsaturated operations rely on (fx::proven).
      throw std::runtime_error("fixed plan: node " + std::to_string(id) + " has range " + std::to_string(R) +
                               ", too large for an int32 format with at least Q" + std::to_string(kMinFrac));
    }
    switch (n.op) {
      case Op::Const: {
        const long double scaled = std::ldexp(static_cast<long double>(n.value), p.frac);
        p.raw_constant = static_cast<std::int64_t>(std::llround(scaled));
        p.error = static_cast<double>(
            std::fabs(std::ldexp(static_cast<long double>(p.raw_constant), -p.frac) - static_cast<long double>(n.value)));
        p.error = up(p.error);
        break;
      }
      case Op::Var: {
        auto it = input_frac.find(n.var);
        if (it == input_frac.end()) throw std::invalid_argument("fixed plan: no format for input " + std::to_string(n.var));
        p.frac = it->second;
        plan.input_frac[n.var] = p.frac;
        p.error = half_ulp(p.frac);
        break;
      }
      case Op::Sin:
      case Op::Cos:
        p.frac = kTrigFrac;
        p.error = up(kSinCosError + std::ldexp(1.0, -(kAngleFrac + 1)));
        break;
      case Op::Neg: p.error = up(P(n.a).error + (p.frac < P(n.a).frac ? ulp(p.frac) : 0.0)); break;
      // ||x~| - |x|| <= |x~ - x|: the operand's error passes through unchanged.
      case Op::Abs:
        p.error = p.frac < P(n.a).frac ? up(P(n.a).error + ulp(p.frac)) : P(n.a).error;
        break;
      case Op::Add:
      case Op::Sub: {
        int F = std::max(P(n.a).frac, P(n.b).frac);
        double align = 0;
        if (std::abs(P(n.a).frac - P(n.b).frac) > 30) {
          // fx::add aligns at most 30 bits: the finer operand is first truncated to that.
          F = std::min(P(n.a).frac, P(n.b).frac) + 30;
          align = ulp(F);
        }
        p.error = up(up(up(P(n.a).error + P(n.b).error) + align) + (p.frac < F ? ulp(p.frac) : 0.0));
        break;
      }
      case Op::Mul: {
        const NodePlan& a = P(n.a);
        const NodePlan& b = P(n.b);
        // A product shifted by exactly 32 is the high word of the 64-bit product (SMULL alone
        // on a Cortex-M): worth up to kHighWordProductBits bits of the node's format.
        const int high_word = a.frac + b.frac - 32;
        if (high_word < p.frac && high_word >= p.frac - kHighWordProductBits && high_word >= kMinFrac) {
          p.frac = high_word;
        }
        const double prop = up(up(up(a.range.magnitude() * b.error) + up(b.range.magnitude() * a.error)) +
                               up(a.error * b.error));
        p.error = up(prop + (p.frac < a.frac + b.frac ? ulp(p.frac) : 0.0));
        break;
      }
    }
    if (n.op != Op::Const && !(std::ldexp(up(R + p.error), p.frac) < std::ldexp(1.0, 31))) {
      // The computed value is within R + e of zero; the store must hold that in int32. For
      // a node of ordinary size e < R implies it (R takes at most 2^30 units). A node whose
      // range is below the finest format (Q62, unit 2.2e-19: a product of near-zero terms,
      // 1e-22) has an error bound above its range, yet its few units fit with room to spare.
      char what[200];
      std::snprintf(what, sizeof what,
                    " has range %.3g and error bound %.3g, together beyond its format Q%d (op %d, operands %d %d)", R,
                    p.error, p.frac, static_cast<int>(n.op), n.a, n.b);
      throw std::runtime_error("fixed plan: node " + std::to_string(id) + what);
    }
  }
  return plan;
}

}  // namespace tauguard::fixed
