// The identification's result as the file tauguard-identification-1 (its one reader and
// writer are formats/robot/identified_parameters; docs/identification.md describes the
// fields): the base parameters with their standard errors and confidence bounds, the
// friction per joint, the fit's statistics and where the data came from. The bounds are what the model-based threshold uses as B_Theta~ (eq. 3.36), the
// bound on the error of every base parameter: k standard errors for a kept parameter, and
// for an eliminated one (set to zero) its first-iteration |estimate| + k standard errors,
// since zero is then off by at most that much.
#pragma once

#include <string>
#include <vector>

#include "tauguard/formats/robot/identified_parameters.hpp"
#include "tauguard/identification/estimation/elimination.hpp"
#include "tauguard/identification/regression/column_layout.hpp"

namespace tauguard::identification {

struct ParameterFileInput {
  std::string robot;
  std::vector<std::string> sources;  // the logs
  std::string torque_source;         // sensor / commanded / mass_matrix
  double confidence_sigmas = 3.0;    // k of the bounds
  const ColumnLayout* layout = nullptr;
  const EliminationResult* result = nullptr;
  EliminationOptions elimination;
  bool eliminated = true;            // false: plain least squares (one iteration, nothing dropped)
};

// The bound on the error of column c (see above).
double parameter_bound(const EliminationResult& result, int column, double sigmas);

// The file's content from the fit.
robot::IdentifiedParameters identified_parameters(const ParameterFileInput& in);
std::string parameter_file_text(const ParameterFileInput& in);
void write_parameter_file(const std::string& path, const ParameterFileInput& in);

}  // namespace tauguard::identification
