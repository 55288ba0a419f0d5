// The base parameters as symbolic formulas (GiNaC) in the classical parameters and the
// kinematic lengths, for the table in the model summary and in the generated banner,
// in the layout of the thesis's Table 2.6.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "tauguard/codegen/dynamics/base_parameters.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::dynamics {

class ClosedForm {
 public:
  ClosedForm(const BaseParameterSet& set, const robot::RobotDescription& robot);
  // theta_b[k] as an expression; symbols are named like the classical parameters (XX2,
  // MZ3, M4) and the lengths (d3, a2).
  const GiNaC::ex& formula(std::size_t k) const { return formulas_[k]; }
  // Printed in a fixed order (classical parameters in link order, then by powers of the
  // lengths), independent of GiNaC's internal term order, so generated banners are stable.
  std::string text(std::size_t k) const;
  // Evaluates formula k for given classical parameters and the description's lengths.
  double evaluate(std::size_t k, const Eigen::VectorXd& classical) const;
  std::size_t size() const { return formulas_.size(); }

 private:
  std::vector<GiNaC::ex> formulas_;
  std::vector<std::string> texts_;
  std::map<int, GiNaC::symbol> params_;
  std::vector<GiNaC::symbol> lengths_;
  std::vector<double> length_values_;
};

}  // namespace tauguard::dynamics
