#include "tauguard/codegen/expr/graph.hpp"

#include <bit>
#include <cassert>
#include <cmath>
#include <utility>

namespace tauguard::expr {

bool Ex::is_const() const { return g_->node(id_).op == Op::Const; }
bool Ex::is_zero() const { return is_const() && g_->node(id_).value == 0.0; }
bool Ex::is_one() const { return is_const() && g_->node(id_).value == 1.0; }
double Ex::const_value() const {
  assert(is_const());
  return g_->node(id_).value;
}

std::size_t Graph::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t v) {
    h ^= v;
    h *= 1099511628211ull;
  };
  mix(static_cast<std::uint64_t>(k.op));
  mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.a)));
  mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.b)));
  mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.var)));
  mix(k.bits);
  return static_cast<std::size_t>(h);
}

Graph::Graph() {
  nodes_.reserve(1 << 12);
  constant(0.0);  // id 0
  constant(1.0);  // id 1
}

Ex Graph::intern(const Node& n) {
  // -0.0 and 0.0 are one constant, so that x*0 folds the same way whatever the sign.
  const double v = (n.op == Op::Const && n.value == 0.0) ? 0.0 : n.value;
  const Key key{n.op, n.a, n.b, n.var, std::bit_cast<std::uint64_t>(v)};
  if (auto it = index_.find(key); it != index_.end()) return Ex(this, it->second);
  const int id = static_cast<int>(nodes_.size());
  Node stored = n;
  stored.value = v;
  nodes_.push_back(stored);
  index_.emplace(key, id);
  return Ex(this, id);
}

int Graph::scaled_term(Ex e, double& c) const {
  const Node& m = node(e.id());
  if (m.op == Op::Mul && node(m.a).op == Op::Const) {
    c = node(m.a).value;
    return m.b;
  }
  c = 1.0;
  return e.id();
}

Ex Graph::constant(double v) {
  assert(std::isfinite(v));
  Node n{Op::Const};
  n.value = v;
  return intern(n);
}

Ex Graph::var(int index) {
  Node n{Op::Var};
  n.var = index;
  return intern(n);
}

Ex Graph::sin_of(int var_index) {
  Node n{Op::Sin};
  n.var = var_index;
  return intern(n);
}

Ex Graph::cos_of(int var_index) {
  Node n{Op::Cos};
  n.var = var_index;
  return intern(n);
}

Ex Graph::neg(Ex a) {
  const Node& na = node(a.id());
  if (na.op == Op::Const) return constant(-na.value);
  if (na.op == Op::Neg) return Ex(this, na.a);
  if (na.op == Op::Sub) return sub(Ex(this, na.b), Ex(this, na.a));
  Node n{Op::Neg};
  n.a = a.id();
  return intern(n);
}

Ex Graph::abs(Ex a) {
  const Node na = node(a.id());  // a copy: the calls below may grow nodes_
  if (na.op == Op::Const) return constant(std::fabs(na.value));
  if (na.op == Op::Abs) return a;
  if (na.op == Op::Neg) return abs(Ex(this, na.a));
  // A constant factor is positive here (mul() moves signs out into a Neg), so |c x| is
  // c |x|: the absolute values of c x and of x share one node.
  if (na.op == Op::Mul && node(na.a).op == Op::Const) {
    const Ex c = constant(std::fabs(node(na.a).value));
    return mul(c, abs(Ex(this, na.b)));
  }
  // A square is never negative, in double and in fixed point (the product of a raw value
  // with itself, rounded symmetrically), so |x x| is x x.
  if (na.op == Op::Mul && na.a == na.b) return a;
  Node n{Op::Abs};
  n.a = a.id();
  return intern(n);
}

Ex Graph::add(Ex a, Ex b) {
  if (a.is_zero()) return b;
  if (b.is_zero()) return a;
  if (a.is_const() && b.is_const()) return constant(a.const_value() + b.const_value());
  const Node& na = node(a.id());
  const Node& nb = node(b.id());
  if (nb.op == Op::Neg) return sub(a, Ex(this, nb.a));
  if (na.op == Op::Neg) return sub(b, Ex(this, na.a));
  // c1*x + c2*x -> (c1 + c2)*x, and x + c*x -> (1 + c)*x
  {
    double ca = 0, cb = 0;
    const int xa = scaled_term(a, ca), xb = scaled_term(b, cb);
    if (xa == xb) return mul(constant(ca + cb), Ex(this, xa));
  }
  if (a.id() > b.id()) std::swap(a, b);  // commutative: canonical operand order
  Node n{Op::Add};
  n.a = a.id();
  n.b = b.id();
  return intern(n);
}

Ex Graph::sub(Ex a, Ex b) {
  if (b.is_zero()) return a;
  if (a.is_zero()) return neg(b);
  if (a.id() == b.id()) return zero();
  if (a.is_const() && b.is_const()) return constant(a.const_value() - b.const_value());
  const Node& nb = node(b.id());
  if (nb.op == Op::Neg) return add(a, Ex(this, nb.a));
  const Node& na = node(a.id());
  if (na.op == Op::Neg) return neg(add(Ex(this, na.a), b));
  {
    // c1*x - c2*x -> (c1 - c2)*x
    double ca = 0, cb = 0;
    const int xa = scaled_term(a, ca), xb = scaled_term(b, cb);
    if (xa == xb) return mul(constant(ca - cb), Ex(this, xa));
  }
  Node n{Op::Sub};
  n.a = a.id();
  n.b = b.id();
  return intern(n);
}

Ex Graph::mul(Ex a, Ex b) {
  if (a.is_zero() || b.is_zero()) return zero();
  if (a.is_one()) return b;
  if (b.is_one()) return a;
  if (a.is_const() && b.is_const()) return constant(a.const_value() * b.const_value());
  if (b.is_const()) std::swap(a, b);  // constant first
  if (a.is_const() && a.const_value() == -1.0) return neg(b);
  const Node& na = node(a.id());
  const Node& nb = node(b.id());
  // Signs move outwards so that x*(-y) and -(x*y) share one node.
  if (na.op == Op::Neg) return neg(mul(Ex(this, na.a), b));
  if (nb.op == Op::Neg) return neg(mul(a, Ex(this, nb.a)));
  if (a.is_const() && a.const_value() < 0.0) return neg(mul(constant(-a.const_value()), b));
  // c1 * (c2 * x) -> (c1*c2) * x
  if (a.is_const() && nb.op == Op::Mul && node(nb.a).op == Op::Const) {
    return mul(constant(a.const_value() * node(nb.a).value), Ex(this, nb.b));
  }
  if (!a.is_const() && a.id() > b.id()) std::swap(a, b);
  Node n{Op::Mul};
  n.a = a.id();
  n.b = b.id();
  return intern(n);
}

Ex operator+(Ex a, Ex b) { return a.graph()->add(a, b); }
Ex operator-(Ex a, Ex b) { return a.graph()->sub(a, b); }
Ex operator*(Ex a, Ex b) { return a.graph()->mul(a, b); }
Ex operator-(Ex a) { return a.graph()->neg(a); }
Ex abs(Ex a) { return a.graph()->abs(a); }
Ex operator*(double c, Ex b) { return b.graph()->mul(b.graph()->constant(c), b); }
Ex& operator+=(Ex& a, Ex b) { return a = a + b; }
Ex& operator-=(Ex& a, Ex b) { return a = a - b; }

std::vector<char> reachable(const Graph& g, const std::vector<Ex>& roots) {
  std::vector<char> mark(static_cast<std::size_t>(g.size()), 0);
  for (const Ex& r : roots) mark[static_cast<std::size_t>(r.id())] = 1;
  // Operands have smaller ids, so one backward sweep marks everything.
  for (int id = g.size() - 1; id >= 0; --id) {
    if (!mark[static_cast<std::size_t>(id)]) continue;
    const Node& n = g.node(id);
    if (n.a >= 0) mark[static_cast<std::size_t>(n.a)] = 1;
    if (n.b >= 0) mark[static_cast<std::size_t>(n.b)] = 1;
  }
  return mark;
}

}  // namespace tauguard::expr
