// Proven value ranges of every node of an expression graph over declared input ranges.
//
// Interval arithmetic, made sound in floating point by rounding every bound outwards, and
// tightened by one rule that plain intervals miss: a rotation. For a sum or difference
// s_a * cos(q) * X  +-  s_b * sin(q) * Y  of the same joint angle,
//   |value| <= sqrt((s_a max|X|)^2 + (s_b max|Y|)^2)          (Cauchy-Schwarz, c^2 + s^2 = 1)
// which stops the range of a vector component from growing by up to 2 at every link frame
// that rotates it. The result is intersected with the plain interval.
#pragma once

#include <map>
#include <vector>

#include "tauguard/codegen/expr/graph.hpp"

namespace tauguard::fixed {

struct Interval {
  double lo = 0;
  double hi = 0;
  double magnitude() const;  // max(|lo|, |hi|)
};

// Range of sin or cos over [lo, hi] (exact extrema, rounded outwards).
Interval sin_range(Interval x);
Interval cos_range(Interval x);

// Ranges of the nodes reachable from `outputs` (indexed by node id; others are left
// [0, 0]). `inputs` gives the declared range of every input the graph uses.
std::vector<Interval> analyse_ranges(const expr::Graph& g, const std::vector<expr::Ex>& outputs,
                                     const std::map<int, Interval>& inputs);

}  // namespace tauguard::fixed
