#include "tauguard/codegen/expr/evaluate.hpp"

#include <cmath>
#include <stdexcept>

namespace tauguard::expr {

Evaluator::Evaluator(const Graph& g, std::vector<Ex> outputs) : g_(g), outputs_(std::move(outputs)) {
  const std::vector<char> mark = reachable(g, outputs_);
  for (int id = 0; id < g.size(); ++id) {
    if (mark[static_cast<std::size_t>(id)]) order_.push_back(id);
  }
  values_.assign(static_cast<std::size_t>(g.size()), 0.0);
}

void Evaluator::run(std::span<const double> in, std::span<double> out) {
  if (out.size() != outputs_.size()) throw std::invalid_argument("Evaluator::run: output size mismatch");
  auto input = [&in](int var) {
    if (var < 0 || static_cast<std::size_t>(var) >= in.size()) {
      throw std::out_of_range("Evaluator::run: input " + std::to_string(var) + " not supplied");
    }
    return in[static_cast<std::size_t>(var)];
  };
  for (int id : order_) {
    const Node& n = g_.node(id);
    double v = 0.0;
    switch (n.op) {
      case Op::Const: v = n.value; break;
      case Op::Var: v = input(n.var); break;
      case Op::Sin: v = std::sin(input(n.var)); break;
      case Op::Cos: v = std::cos(input(n.var)); break;
      case Op::Add: v = values_[static_cast<std::size_t>(n.a)] + values_[static_cast<std::size_t>(n.b)]; break;
      case Op::Sub: v = values_[static_cast<std::size_t>(n.a)] - values_[static_cast<std::size_t>(n.b)]; break;
      case Op::Mul: v = values_[static_cast<std::size_t>(n.a)] * values_[static_cast<std::size_t>(n.b)]; break;
      case Op::Neg: v = -values_[static_cast<std::size_t>(n.a)]; break;
      case Op::Abs: v = std::fabs(values_[static_cast<std::size_t>(n.a)]); break;
    }
    values_[static_cast<std::size_t>(id)] = v;
  }
  for (std::size_t i = 0; i < outputs_.size(); ++i) out[i] = values_[static_cast<std::size_t>(outputs_[i].id())];
}

std::vector<double> Evaluator::run(std::span<const double> inputs) {
  std::vector<double> out(outputs_.size());
  run(inputs, out);
  return out;
}

}  // namespace tauguard::expr
