#include "tauguard/codegen/emit/cpp_function.hpp"

#include <charconv>
#include <sstream>
#include <stdexcept>

namespace tauguard::emit {

using expr::Ex;
using expr::Node;
using expr::Op;

std::string OpCount::text() const {
  std::ostringstream os;
  os << add << " add, " << mul << " mul, " << neg << " neg, " << sin << " sin, " << cos << " cos";
  if (abs > 0) os << ", " << abs << " abs";
  return os.str();
}

OpCount count_ops(const expr::Graph& g, const std::vector<Ex>& outputs) {
  const auto mark = expr::reachable(g, outputs);
  OpCount c;
  for (int id = 0; id < g.size(); ++id) {
    if (!mark[static_cast<std::size_t>(id)]) continue;
    switch (g.node(id).op) {
      case Op::Add:
      case Op::Sub: ++c.add; break;
      case Op::Mul: ++c.mul; break;
      case Op::Neg: ++c.neg; break;
      case Op::Abs: ++c.abs; break;
      case Op::Sin: ++c.sin; break;
      case Op::Cos: ++c.cos; break;
      default: break;
    }
  }
  return c;
}

std::string literal(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) throw std::runtime_error("literal: to_chars failed");
  std::string s(buf, end);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string signature(const FunctionSpec& f, int dof) {
  const std::string n = std::to_string(dof);
  std::string s = "void " + f.name + "(const double (&q)[" + n + "]";
  if (f.takes_qd) s += ", const double (&qd)[" + n + "]";
  if (f.takes_qdd) s += ", const double (&qdd)[" + n + "]";
  s += ", double (&" + f.out_name + ")[" + std::to_string(f.outputs.size()) + "])";
  return s;
}

std::string definition(const expr::Graph& g, const FunctionSpec& f, int dof) {
  const auto mark = expr::reachable(g, f.outputs);
  std::vector<int> uses(static_cast<std::size_t>(g.size()), 0);
  for (int id = 0; id < g.size(); ++id) {
    if (!mark[static_cast<std::size_t>(id)]) continue;
    const Node& n = g.node(id);
    if (n.a >= 0) ++uses[static_cast<std::size_t>(n.a)];
    if (n.b >= 0) ++uses[static_cast<std::size_t>(n.b)];
  }
  for (const Ex& o : f.outputs) ++uses[static_cast<std::size_t>(o.id())];

  auto input = [&](int var) -> std::string {
    if (var < dof) return "q[" + std::to_string(var) + "]";
    if (var < 2 * dof) {
      if (!f.takes_qd) throw std::logic_error(f.name + ": uses qd but does not take it");
      return "qd[" + std::to_string(var - dof) + "]";
    }
    if (var < 3 * dof) {
      if (!f.takes_qdd) throw std::logic_error(f.name + ": uses qdd but does not take it");
      return "qdd[" + std::to_string(var - 2 * dof) + "]";
    }
    throw std::logic_error(f.name + ": uses an input that is not a function argument");
  };

  std::ostringstream body;
  body << "  (void)q;\n";
  if (f.takes_qd) body << "  (void)qd;\n";
  if (f.takes_qdd) body << "  (void)qdd;\n";
  std::vector<std::string> text(static_cast<std::size_t>(g.size()));
  int temps = 0;
  for (int id = 0; id < g.size(); ++id) {
    if (!mark[static_cast<std::size_t>(id)]) continue;
    const Node& n = g.node(id);
    auto T = [&](int child) -> const std::string& { return text[static_cast<std::size_t>(child)]; };
    std::string e;
    bool leaf = false;
    switch (n.op) {
      case Op::Const:
        e = n.value < 0 ? "(" + literal(n.value) + ")" : literal(n.value);
        leaf = true;
        break;
      case Op::Var: e = input(n.var); leaf = true; break;
      case Op::Sin:
        body << "  const double s" << n.var << " = std::sin(" << input(n.var) << ");\n";
        e = "s" + std::to_string(n.var);
        leaf = true;
        break;
      case Op::Cos:
        body << "  const double c" << n.var << " = std::cos(" << input(n.var) << ");\n";
        e = "c" + std::to_string(n.var);
        leaf = true;
        break;
      case Op::Add: e = "(" + T(n.a) + " + " + T(n.b) + ")"; break;
      case Op::Sub: e = "(" + T(n.a) + " - " + T(n.b) + ")"; break;
      case Op::Mul: e = T(n.a) + "*" + T(n.b); break;
      case Op::Neg: e = "(-" + T(n.a) + ")"; break;
      case Op::Abs: e = "std::fabs(" + T(n.a) + ")"; break;
    }
    if (!leaf && uses[static_cast<std::size_t>(id)] >= 2) {
      const std::string name = "t" + std::to_string(temps++);
      body << "  const double " << name << " = " << e << ";\n";
      e = name;
    }
    text[static_cast<std::size_t>(id)] = e;
  }
  for (std::size_t k = 0; k < f.outputs.size(); ++k) {
    body << "  " << f.out_name << "[" << k << "] = " << text[static_cast<std::size_t>(f.outputs[k].id())] << ";\n";
  }
  std::ostringstream os;
  os << "// Operations: " << count_ops(g, f.outputs).text() << ".\n";
  os << signature(f, dof) << " {\n" << body.str() << "}\n";
  return os.str();
}

}  // namespace tauguard::emit
