// Prints a fixed-point plan as one integer-only straight-line C++ function: inputs are
// clamped to their declared ranges (raising the saturation flag when one is outside),
// joint angles go through fx::sincos_q28 once each, and every node is one fx::proven::
// operation (truncated, not clamped: the plan proves it stays in range) whose template
// arguments are its operands' and its own Q formats.
#pragma once

#include <string>
#include <vector>

#include "tauguard/codegen/expr/graph.hpp"
#include "tauguard/codegen/fixed/fixed_plan.hpp"

namespace tauguard::emit {

struct FixedOpCount {
  int add = 0, mul = 0, neg = 0, sincos = 0, rescale = 0, abs = 0;
  int total() const { return add + mul + neg + sincos + rescale + abs; }
  std::string text() const;  // ", N abs" only when there are any (as OpCount::text)
};

struct FixedFunctionSpec {
  std::string name;  // e.g. "gravity_fx"
  bool takes_qd = false;
  bool takes_qdd = false;
  std::vector<expr::Ex> outputs;
};

std::string fixed_signature(const FixedFunctionSpec& f, int dof);
// The definition; `ops` receives its operation counts.
std::string fixed_definition(const expr::Graph& g, const fixed::FixedPlan& plan, const FixedFunctionSpec& f,
                             int dof, const std::vector<fixed::Interval>& input_ranges, FixedOpCount& ops);

}  // namespace tauguard::emit
