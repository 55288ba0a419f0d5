// Prints an expression graph as one straight-line C++ function: sin/cos of the joint
// angles first, then one `const double` per node used more than once, single-use nodes
// inlined, every output stored once. No loops, no branches, no allocation.
#pragma once

#include <string>
#include <vector>

#include "tauguard/codegen/expr/graph.hpp"

namespace tauguard::emit {

struct OpCount {
  int add = 0;  // additions and subtractions
  int mul = 0;
  int neg = 0;
  int sin = 0;
  int cos = 0;
  int abs = 0;
  int total() const { return add + mul + neg + sin + cos + abs; }
  // "412 add, 530 mul, 12 neg, 7 sin, 7 cos" (", 9 abs" appended only when there are any,
  // so the counts of the functions without |x| read as they always have).
  std::string text() const;
};

OpCount count_ops(const expr::Graph& g, const std::vector<expr::Ex>& outputs);

struct FunctionSpec {
  std::string name;
  std::vector<std::string> doc;  // comment lines above the declaration
  bool takes_qd = false;
  bool takes_qdd = false;
  std::string out_name;
  std::vector<expr::Ex> outputs;
};

// "void name(const double (&q)[7], ..., double (&out)[N])" (no trailing ';').
std::string signature(const FunctionSpec& f, int dof);
// The full definition, with its operation count in a leading comment.
std::string definition(const expr::Graph& g, const FunctionSpec& f, int dof);
// A double literal that reads back to exactly `v`.
std::string literal(double v);

}  // namespace tauguard::emit
