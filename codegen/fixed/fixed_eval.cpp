#include "tauguard/codegen/fixed/fixed_eval.hpp"

#include <cmath>
#include <stdexcept>

#include "tauguard/firmware/fixed/trig.hpp"

namespace tauguard::fixed {

using expr::Node;
using expr::Op;

std::int64_t declared_raw(double value, int frac) { return std::llround(std::ldexp(value, frac)); }

FixedEvaluator::FixedEvaluator(const expr::Graph& g, const FixedPlan& plan, std::vector<expr::Ex> outputs,
                               std::vector<Interval> declared, int dof)
    : g_(g), plan_(plan), outputs_(std::move(outputs)), declared_(std::move(declared)), dof_(dof) {
  const auto mark = expr::reachable(g, outputs_);
  for (int id = 0; id < g.size(); ++id) {
    if (mark[static_cast<std::size_t>(id)]) order_.push_back(id);
  }
}

int FixedEvaluator::output_frac(std::size_t k) const {
  return outputs_[k].is_zero() ? 0 : plan_.nodes[static_cast<std::size_t>(outputs_[k].id())].frac;
}

std::vector<std::int32_t> FixedEvaluator::run(const std::vector<std::int32_t>& in, fx::Status& st) const {
  auto frac_of_input = [&](int var) {
    return var < dof_ ? kAngleFrac : frac_for(declared_[static_cast<std::size_t>(var)].magnitude());
  };
  auto clamped = [&](int var) {
    const auto& r = declared_[static_cast<std::size_t>(var)];
    const int f = frac_of_input(var);
    return fx::clamp_input(in[static_cast<std::size_t>(var)], static_cast<std::int32_t>(declared_raw(r.lo, f)),
                           static_cast<std::int32_t>(declared_raw(r.hi, f)), st);
  };
  // The emitted functions check every input they take; this evaluator takes all.
  for (int v = 0; v < static_cast<int>(in.size()); ++v) (void)clamped(v);
  std::vector<std::int32_t> val(static_cast<std::size_t>(g_.size()), 0);
  auto F = [&](int c) { return plan_.nodes[static_cast<std::size_t>(c)].frac; };
  auto V = [&](int c) { return val[static_cast<std::size_t>(c)]; };
  for (int id : order_) {
    const Node& n = g_.node(id);
    const int fo = F(id);
    std::int32_t r = 0;
    switch (n.op) {
      case Op::Const: r = static_cast<std::int32_t>(plan_.nodes[static_cast<std::size_t>(id)].raw_constant); break;
      case Op::Var: r = clamped(n.var); break;
      case Op::Sin: r = fx::sincos_q28(clamped(n.var)).sin_q30; break;
      case Op::Cos: r = fx::sincos_q28(clamped(n.var)).cos_q30; break;
      case Op::Neg: r = fx::neg_floor_dyn(V(n.a), F(n.a), fo, st); break;
      case Op::Abs: r = fx::abs_floor_dyn(V(n.a), F(n.a), fo, st); break;
      case Op::Add:
      case Op::Sub: {
        std::int32_t a = V(n.a), b = V(n.b);
        int fa = F(n.a), fb = F(n.b);
        if (fa - fb > 30) {
          a = fx::rescale_floor_dyn(a, fa, fb + 30, st);
          fa = fb + 30;
        } else if (fb - fa > 30) {
          b = fx::rescale_floor_dyn(b, fb, fa + 30, st);
          fb = fa + 30;
        }
        r = fx::add_floor_dyn(a, b, fa, fb, fo, n.op == Op::Sub, st);
        break;
      }
      case Op::Mul: r = fx::mul_floor_dyn(V(n.a), V(n.b), F(n.a), F(n.b), fo, st); break;
    }
    val[static_cast<std::size_t>(id)] = r;
  }
  std::vector<std::int32_t> out;
  for (const auto& o : outputs_) out.push_back(V(o.id()));
  return out;
}

}  // namespace tauguard::fixed
