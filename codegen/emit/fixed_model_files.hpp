// The generated fixed-point model files of one robot: <robot>_model_fx.hpp (formats and
// declarations, integer-only), <robot>_model_fx.cpp (the functions the detector calls:
// what a firmware image compiles), <robot>_model_fx_aux.cpp (the others), and
// <robot>_model_fx_report.json plus <robot>_model_fx_bounds.hpp (host-only: the proven
// ranges, formats and error bounds of every output, for tests and tools).
#pragma once

#include <string>
#include <vector>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/codegen/emit/model_files.hpp"
#include "tauguard/codegen/fixed/fixed_plan.hpp"

namespace tauguard::emit {

struct FixedOutputReport {
  fixed::Interval range;
  int frac = 0;
  double bound = 0;
};

struct FixedFunctionReport {
  std::string name;
  std::vector<FixedOutputReport> outputs;
  double worst_bound = 0;
  std::string ops;
  int total_ops = 0;
};

struct FixedModelFiles {
  std::vector<std::pair<std::string, std::string>> files;  // (name, contents)
  std::vector<FixedFunctionReport> reports;
  // Bounds on |error| of Y_b theta_b and Y_C' theta_b per joint: the regressor-times-
  // parameter products, from the entries' bounds and |theta_b| (theta_b exact).
  std::vector<double> regressor_product_bound, coriolis_regressor_product_bound;
};

// Declared input ranges of a robot by input number, widened by half a unit of the input's
// format (what rounding a real input inside its range can add).
std::map<int, fixed::Interval> fixed_input_ranges(const robot::RobotDescription& robot);
std::vector<fixed::Interval> declared_input_ranges(const robot::RobotDescription& robot);

FixedModelFiles emit_fixed_model_files(const dynamics::DerivedModel& model, const Provenance& provenance);

}  // namespace tauguard::emit
