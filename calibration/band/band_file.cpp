#include "band/band_file.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace tauguard::calibration::band {
namespace {

std::string list(const std::vector<ComponentMax>& v) {
  std::string s = "[";
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + bound_text(v[k].value);
  return s + "]";
}

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + bound_text(v[k]);
  return s + "]";
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

}  // namespace

std::string bound_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  // Step up in the 6th digit until the printed value is not below v.
  for (int i = 0; i < 4 && std::strtod(buf, nullptr) < v; ++i) {
    const double ulp6 = std::pow(10.0, std::floor(std::log10(v)) - 5);
    std::snprintf(buf, sizeof buf, "%.6g", std::strtod(buf, nullptr) + ulp6);
  }
  return buf;
}

void write_band_file(std::ostream& out, const BandFileContent& c) {
  out << "# Model band of " << c.robot << " measured by tauguard-band (calibration/band/, docs/calibration.md,\n"
      << "# \"The model-based band\"). Format: docs/robot-description.md, \"Model band\".\n";
  for (const std::string& l : c.header_lines) out << "# " << l << "\n";
  if (!c.band_constant.empty()) {
    out << "# Recommended detector model_band_constant per joint (|tau~_L| + |tau~_fr| + B_d, N m; not a\n"
        << "# field of this format): " << list(c.band_constant) << "\n";
  }
  out << "format: tauguard-model-band-1\n";
  out << "robot: " << c.robot << "\n";
  out << "B_Q:\n";
  out << "  # rad/s^2, joints 1.." << c.bounds.n << "\n";
  out << "  qdd: " << list(c.bounds.qdd) << "\n";
  out << "  # rad^2/s^2, pairs (1,2) (1,3) ... (" << c.bounds.n - 1 << "," << c.bounds.n << ")\n";
  out << "  qd_products: " << list(c.bounds.qd_products) << "\n";
  out << "  # rad^2/s^2, joints 1.." << c.bounds.n << "\n";
  out << "  qd_squares: " << list(c.bounds.qd_squares) << "\n";
  out << "B_theta:\n";
  if (c.theta_relative) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", c.theta_relative_value);
    out << "  relative: " << buf << "\n";
  } else {
    out << "  absolute: " << list(c.theta_absolute) << "\n";
  }
  // As the shipped files: the proven constant bounds keep the generated band cheap.
  out << "cross_term: bound\n";
  out << "velocity_terms: bound\n";
  out << "source: " << quoted(c.source) << "\n";
}

}  // namespace tauguard::calibration::band
