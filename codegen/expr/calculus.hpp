// Symbolic differentiation and substitution on the expression graph. Results are new
// nodes of the same graph, built through its folding constructors, so derivatives of
// polynomial terms collapse to constants and shared subexpressions stay shared.
#pragma once

#include <map>
#include <vector>

#include "tauguard/codegen/expr/graph.hpp"

namespace tauguard::expr {

// Forward mode: the derivative of each root along the tangent `dvar` (input number ->
// d input / d t). Inputs absent from the map are constant. Sin/Cos nodes are functions of
// their input, so d sin(x) = cos(x) dx. Both modes throw std::invalid_argument on a root
// that depends on |x| (Op::Abs): it is not differentiable at 0.
std::vector<Ex> directional_derivative(Graph& g, const std::vector<Ex>& roots, const std::map<int, Ex>& dvar);

// Reverse mode: the gradient of the scalar `f` with respect to each input in `vars`.
std::vector<Ex> gradient(Graph& g, Ex f, const std::vector<int>& vars);

// Replaces inputs by expressions (for example a constant) and rebuilds the roots, so that
// the folding constructors simplify what the substitution made constant.
std::vector<Ex> substitute(Graph& g, const std::vector<Ex>& roots, const std::map<int, Ex>& replacement);

}  // namespace tauguard::expr
