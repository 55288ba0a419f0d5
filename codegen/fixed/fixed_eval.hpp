// Runs a fixed-point plan on raw inputs exactly as the emitted code does (the same
// fx:: operations of firmware/fixed/q_format.hpp, with the formats as arguments), for
// robots whose fixed code is not compiled in. Tests check it bit for bit against the
// compiled code of the shipped robots.
#pragma once

#include <cstdint>
#include <vector>

#include "tauguard/codegen/expr/graph.hpp"
#include "tauguard/codegen/fixed/fixed_plan.hpp"
#include "tauguard/firmware/fixed/q_format.hpp"

namespace tauguard::fixed {

// The declared bound of an input in raw units, as the emitted range checks use it.
std::int64_t declared_raw(double value, int frac);

class FixedEvaluator {
 public:
  // `declared`: declared input ranges by input number (not widened); `dof` joints.
  FixedEvaluator(const expr::Graph& g, const FixedPlan& plan, std::vector<expr::Ex> outputs,
                 std::vector<Interval> declared, int dof);
  // raw_inputs: [q in Q28, qd in their formats, qdd in their formats]; returns raw outputs.
  std::vector<std::int32_t> run(const std::vector<std::int32_t>& raw_inputs, fx::Status& st) const;
  int output_frac(std::size_t k) const;

 private:
  const expr::Graph& g_;
  const FixedPlan& plan_;
  std::vector<expr::Ex> outputs_;
  std::vector<Interval> declared_;
  int dof_;
  std::vector<int> order_;
};

}  // namespace tauguard::fixed
