// The fixed-point plan of a set of outputs: for every node its proven range, its Q format
// (int32 with `frac` fractional bits) chosen so that it cannot overflow, and a sound bound
// on its absolute error against exact arithmetic on the exact inputs.
//
// Error propagation (e = error bound, R = proven magnitude, rho = the store's truncation,
// one unit of the node's last place when bits are dropped, 0 when the store is exact;
// constants and inputs are rounded, half a unit):
//   constant   |round(c 2^f) 2^-f - c|          input     2^-(f+1)  (quantising the real input)
//   sin, cos   5e-9 (fx::sincos_q28) + 2^-29 (the angle quantised to Q28)
//   a +- b     e_a + e_b + rho                   -a, |a|   e_a (+ rho on a format change)
//   a * b      R_a e_b + R_b e_a + e_a e_b + rho
// A format is 30 - ceil(log2 R) fractional bits (at most kMaxFrac), so the proven range
// uses at most half of int32; the plan checks that R + e fits int32 in that format, so the
// computed value cannot overflow either (docs/fixed-point.md, "Formats and error bounds"). A
// product whose operands' formats add up to at most kHighWordProductBits more than 32 plus
// that format takes Fa + Fb - 32 instead: coarser by those bits, and its store is then the
// high word of the int64 product, no shift at all (docs/fixed-point.md, "Rounding").
#pragma once

#include <map>
#include <stdexcept>
#include <vector>

#include "tauguard/codegen/expr/graph.hpp"
#include "tauguard/codegen/fixed/range_analysis.hpp"

namespace tauguard::fixed {

inline constexpr double kSinCosError = 5e-9;  // fx::sincos_q28, see firmware/fixed/trig.hpp
inline constexpr int kAngleFrac = 28;         // joint angles enter in Q28
inline constexpr int kTrigFrac = 30;          // sin/cos come out in Q30
inline constexpr int kMinFrac = -30;
// Fractional bits a product may give up to be stored as the high word of its int64 value:
// on the LWR this takes a third of the instructions off observer_terms_fx on a Cortex-M4
// and raises its proven bound by about 40 % (docs/fixed-point.md).
inline constexpr int kHighWordProductBits = 3;
inline constexpr int kMaxFrac = 62;

struct NodePlan {
  Interval range;
  int frac = 0;
  double error = 0;
  std::int64_t raw_constant = 0;  // for Const nodes: the stored integer
};

struct FixedPlan {
  std::vector<NodePlan> nodes;  // by node id (reachable nodes only are meaningful)
  std::vector<char> used;
  std::map<int, int> input_frac;  // format of every plain input (qd, qdd)
};

int frac_for(double magnitude);

// `inputs`: ranges by input number (joint angles enter only through sin/cos, in Q28);
// `input_frac`: the format of every plain input (qd, qdd), as the function's callers
// deliver them.
FixedPlan plan_fixed(const expr::Graph& g, const std::vector<expr::Ex>& outputs, const std::map<int, Interval>& inputs,
                     const std::map<int, int>& input_frac);

}  // namespace tauguard::fixed
