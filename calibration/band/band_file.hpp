// The measured bounds as a tauguard-model-band-1 file (docs/robot-description.md, "Model
// band"), through the format's one writer (formats/robot/model_band: every bound rounded UP
// to 6 significant digits). The band format has no field for the per-joint constant (it is
// a detector parameter, model_band_constant), so the recommendation goes into a comment.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "tauguard/calibration/band/q_errors.hpp"

namespace tauguard::calibration::band {

struct BandFileContent {
  std::string robot;
  QErrorBounds bounds;
  bool theta_relative = true;
  double theta_relative_value = 0.02;
  std::vector<double> theta_absolute;     // when !theta_relative
  std::vector<std::string> header_lines;  // comments: how the numbers were made
  std::vector<double> band_constant;      // recommended model_band_constant per joint (comment)
  std::string source;
};

// "%.6g" of v rounded up (v >= 0): robot::bound_text.
std::string bound_text(double v);

void write_band_file(std::ostream& out, const BandFileContent& c);

}  // namespace tauguard::calibration::band
