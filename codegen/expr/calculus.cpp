#include "tauguard/codegen/expr/calculus.hpp"

#include <stdexcept>

namespace tauguard::expr {
namespace {
std::size_t at(int id) { return static_cast<std::size_t>(id); }

// |x| is not differentiable at 0, and the graph has no sign(x) node to write its
// derivative elsewhere with. Only the model-based thresholds use |x|, and nothing
// differentiates them, so a derivative through |x| is refused instead of half-supported.
constexpr const char* kAbsNotDifferentiable =
    "cannot differentiate through |x| (Op::Abs): it is not differentiable at 0; differentiate before taking "
    "absolute values";
}  // namespace

std::vector<Ex> directional_derivative(Graph& g, const std::vector<Ex>& roots, const std::map<int, Ex>& dvar) {
  const int limit = g.size();  // nodes created below are not part of the roots
  const std::vector<char> mark = reachable(g, roots);
  std::vector<int> d(at(limit), -1);
  auto tangent = [&](int var) -> Ex {
    auto it = dvar.find(var);
    return it == dvar.end() ? g.zero() : it->second;
  };
  for (int id = 0; id < limit; ++id) {
    if (!mark[at(id)]) continue;
    const Node n = g.node(id);  // copy: g grows below
    auto D = [&](int child) { return Ex(&g, d[at(child)]); };
    auto E = [&](int child) { return Ex(&g, child); };
    Ex r;
    switch (n.op) {
      case Op::Const: r = g.zero(); break;
      case Op::Var: r = tangent(n.var); break;
      case Op::Sin: r = g.mul(g.cos_of(n.var), tangent(n.var)); break;
      case Op::Cos: r = g.neg(g.mul(g.sin_of(n.var), tangent(n.var))); break;
      case Op::Add: r = g.add(D(n.a), D(n.b)); break;
      case Op::Sub: r = g.sub(D(n.a), D(n.b)); break;
      case Op::Mul: r = g.add(g.mul(D(n.a), E(n.b)), g.mul(E(n.a), D(n.b))); break;
      case Op::Neg: r = g.neg(D(n.a)); break;
      case Op::Abs: throw std::invalid_argument(kAbsNotDifferentiable);
    }
    d[at(id)] = r.id();
  }
  std::vector<Ex> out;
  out.reserve(roots.size());
  for (const Ex& r : roots) out.emplace_back(&g, d[at(r.id())]);
  return out;
}

std::vector<Ex> gradient(Graph& g, Ex f, const std::vector<int>& vars) {
  const int limit = f.id() + 1;
  const std::vector<char> mark = reachable(g, {f});
  std::vector<int> adj(at(limit), -1);
  adj[at(f.id())] = g.one().id();
  std::map<int, Ex> var_adj;
  auto accumulate = [&](int child, Ex contribution) {
    if (contribution.is_zero()) return;
    adj[at(child)] = adj[at(child)] < 0 ? contribution.id() : g.add(Ex(&g, adj[at(child)]), contribution).id();
  };
  auto accumulate_var = [&](int var, Ex contribution) {
    auto [it, inserted] = var_adj.emplace(var, contribution);
    if (!inserted) it->second = g.add(it->second, contribution);
  };
  for (int id = limit - 1; id >= 0; --id) {
    if (!mark[at(id)] || adj[at(id)] < 0) continue;
    const Node n = g.node(id);
    const Ex a(&g, adj[at(id)]);
    switch (n.op) {
      case Op::Const: break;
      case Op::Var: accumulate_var(n.var, a); break;
      case Op::Sin: accumulate_var(n.var, g.mul(a, g.cos_of(n.var))); break;
      case Op::Cos: accumulate_var(n.var, g.neg(g.mul(a, g.sin_of(n.var)))); break;
      case Op::Add: accumulate(n.a, a); accumulate(n.b, a); break;
      case Op::Sub: accumulate(n.a, a); accumulate(n.b, g.neg(a)); break;
      case Op::Mul:
        accumulate(n.a, g.mul(a, Ex(&g, n.b)));
        accumulate(n.b, g.mul(a, Ex(&g, n.a)));
        break;
      case Op::Neg: accumulate(n.a, g.neg(a)); break;
      case Op::Abs: throw std::invalid_argument(kAbsNotDifferentiable);
    }
  }
  std::vector<Ex> out;
  for (int v : vars) {
    auto it = var_adj.find(v);
    out.push_back(it == var_adj.end() ? g.zero() : it->second);
  }
  return out;
}

std::vector<Ex> substitute(Graph& g, const std::vector<Ex>& roots, const std::map<int, Ex>& replacement) {
  const int limit = g.size();
  const std::vector<char> mark = reachable(g, roots);
  std::vector<int> s(at(limit), -1);
  for (int id = 0; id < limit; ++id) {
    if (!mark[at(id)]) continue;
    const Node n = g.node(id);
    auto S = [&](int child) { return Ex(&g, s[at(child)]); };
    Ex r;
    switch (n.op) {
      case Op::Const: r = Ex(&g, id); break;
      case Op::Var: {
        auto it = replacement.find(n.var);
        r = it == replacement.end() ? Ex(&g, id) : it->second;
        break;
      }
      case Op::Sin:
      case Op::Cos:
        if (replacement.count(n.var)) {
          throw std::invalid_argument("substitute: cannot replace an input that appears inside sin/cos");
        }
        r = Ex(&g, id);
        break;
      case Op::Add: r = g.add(S(n.a), S(n.b)); break;
      case Op::Sub: r = g.sub(S(n.a), S(n.b)); break;
      case Op::Mul: r = g.mul(S(n.a), S(n.b)); break;
      case Op::Neg: r = g.neg(S(n.a)); break;
      case Op::Abs: r = g.abs(S(n.a)); break;
    }
    s[at(id)] = r.id();
  }
  std::vector<Ex> out;
  for (const Ex& r : roots) out.emplace_back(&g, s[at(r.id())]);
  return out;
}

}  // namespace tauguard::expr
