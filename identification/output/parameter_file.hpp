// The identification's result file (YAML, format tauguard-identification-1; the fields are
// described in docs/identification.md): the base parameters with their standard errors and
// confidence bounds, the friction per joint, the fit's statistics and where the data came
// from. The bounds are what the model-based threshold uses as B_Theta~ (eq. 3.36), the
// bound on the error of every base parameter: k standard errors for a kept parameter, and
// for an eliminated one (set to zero) its first-iteration |estimate| + k standard errors,
// since zero is then off by at most that much.
#pragma once

#include <string>
#include <vector>

#include "estimation/elimination.hpp"
#include "regression/column_layout.hpp"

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

std::string parameter_file_text(const ParameterFileInput& in);
void write_parameter_file(const std::string& path, const ParameterFileInput& in);

}  // namespace tauguard::identification
