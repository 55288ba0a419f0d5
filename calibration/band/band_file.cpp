#include "tauguard/calibration/band/band_file.hpp"

#include "tauguard/formats/robot/model_band.hpp"

namespace tauguard::calibration::band {
namespace {

std::vector<double> values(const std::vector<ComponentMax>& v) {
  std::vector<double> out;
  for (const ComponentMax& c : v) out.push_back(c.value);
  return out;
}

}  // namespace

std::string bound_text(double v) { return robot::bound_text(v); }

void write_band_file(std::ostream& out, const BandFileContent& c) {
  robot::ModelBand b;
  b.robot = c.robot;
  b.source = c.source;
  b.qdd = values(c.bounds.qdd);
  b.qd_products = values(c.bounds.qd_products);
  b.qd_squares = values(c.bounds.qd_squares);
  b.theta_is_relative = c.theta_relative;
  b.theta_relative = c.theta_relative_value;
  b.theta_absolute = c.theta_absolute;
  // As the shipped files: the proven constant bounds keep the generated band cheap.
  b.cross_term = robot::ModelBand::CrossTerm::bound;
  b.velocity_terms = robot::ModelBand::VelocityTerms::bound;
  std::vector<std::string> comments = {
      "Model band of " + c.robot + " measured by tauguard-band (calibration/band/, docs/calibration.md,",
      "\"The model-based band\"). Format: docs/robot-description.md, \"Model band\"."};
  comments.insert(comments.end(), c.header_lines.begin(), c.header_lines.end());
  if (!c.band_constant.empty()) {
    std::string list = "[";
    for (std::size_t k = 0; k < c.band_constant.size(); ++k) list += (k ? ", " : "") + bound_text(c.band_constant[k]);
    comments.push_back("Recommended detector model_band_constant per joint (|tau~_L| + |tau~_fr| + B_d, N m; not a");
    comments.push_back("field of this format): " + list + "]");
  }
  robot::write_model_band(out, b, comments);
}

}  // namespace tauguard::calibration::band
