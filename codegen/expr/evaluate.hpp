// Numeric evaluation of an expression graph: the reference interpreter that tests and the
// base-parameter analysis use on the very graphs the emitters print.
#pragma once

#include <span>
#include <vector>

#include "tauguard/codegen/expr/graph.hpp"

namespace tauguard::expr {

// A compiled evaluation order for a fixed set of outputs.
class Evaluator {
 public:
  Evaluator(const Graph& g, std::vector<Ex> outputs);
  // Evaluates every output for the input vector `inputs` (indexed by Var number).
  void run(std::span<const double> inputs, std::span<double> out);
  std::vector<double> run(std::span<const double> inputs);
  std::size_t output_count() const { return outputs_.size(); }

 private:
  const Graph& g_;
  std::vector<Ex> outputs_;
  std::vector<int> order_;  // reachable node ids, ascending
  std::vector<double> values_;
};

}  // namespace tauguard::expr
