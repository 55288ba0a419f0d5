// The tauguard-model-band-1 format; docs/robot-description.md describes every field.
#include "tauguard/formats/robot/model_band.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tauguard/formats/common/yaml_field.hpp"

namespace tauguard::robot {
namespace {

using formats::Field;

constexpr const char* kFormat = "tauguard-model-band-1";

// A bound: finite (Field::number checks that) and not negative.
double bound(const Field& f) {
  const double v = f.number();
  if (v < 0) f.fail("a bound must be >= 0, got " + f.text());
  return v;
}

// One value for every element, or a list of exactly `count` values.
std::vector<double> bounds(const Field& f, std::size_t count, const std::string& what) {
  if (!f.is_sequence()) return std::vector<double>(count, bound(f));
  if (f.size() != count) {
    f.fail("expected a number or a list of " + std::to_string(count) + " (" + what + "), got a list of " +
           std::to_string(f.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(bound(f.at(i)));
  return out;
}

// A scalar 'exact' (false) or 'bound' (true); anything else names the field and the value.
bool exact_or_bound(const Field& c) {
  if (c.is_map() || c.is_sequence()) c.fail("expected 'exact' or 'bound'");
  const std::string v = c.text();
  if (v == "exact") return false;
  if (v == "bound") return true;
  c.fail("expected 'exact' or 'bound', got '" + v + "'");
}

ModelBand parse(const YAML::Node& root_node, const std::string& file, const RobotDescription& robot,
                std::size_t base_parameters) {
  const Field root(root_node, "", &file, formats::raise_as<DescriptionError>);
  root.only_keys({"format", "robot", "B_Q", "B_theta", "cross_term", "velocity_terms", "source"});
  const std::string format = root["format"].text();
  if (format != kFormat) root["format"].fail("unsupported format '" + format + "' (expected " + kFormat + ")");
  ModelBand b;
  b.file = file;
  b.robot = root["robot"].text();
  if (b.robot != robot.name) {
    root["robot"].fail("'" + b.robot + "' does not match the robot description's name '" + robot.name + "' (" +
                       robot.file + ")");
  }
  b.source = root["source"].text();
  if (b.source.empty()) root["source"].fail("must say where the numbers come from");

  const std::size_t n = static_cast<std::size_t>(robot.dof());
  const Field q = root["B_Q"];
  q.only_keys({"qdd", "qd_products", "qd_squares"});
  b.qdd = bounds(q["qdd"], n, "one per joint, rad/s^2");
  // A one-joint robot has no products; its qd_products must still be given (0 or []), so
  // that a file never leaves a group out by accident.
  b.qd_products = bounds(q["qd_products"], n * (n - 1) / 2, "one per pair i < j of joints, rad^2/s^2");
  b.qd_squares = bounds(q["qd_squares"], n, "one per joint, rad^2/s^2");

  const Field t = root["B_theta"];
  t.only_keys({"relative", "absolute"});
  const std::string kind = t.one_of("relative", "absolute");
  b.theta_is_relative = kind == "relative";
  if (b.theta_is_relative) {
    b.theta_relative = bound(t["relative"]);
  } else {
    const Field a = t["absolute"];
    if (!a.is_sequence()) a.fail("expected a list of " + std::to_string(base_parameters) + " bounds, one per base parameter");
    b.theta_absolute = bounds(a, base_parameters, "one per base parameter, in the order of kBaseParameters");
  }
  // Both optional; absent means bound (B_c stays an upper bound either way, and the bound
  // is the cheaper form, so a file only has to say so to get the exact one).
  if (root.has("cross_term")) {
    b.cross_term = exact_or_bound(root["cross_term"]) ? ModelBand::CrossTerm::bound : ModelBand::CrossTerm::exact;
  }
  if (root.has("velocity_terms")) {
    b.velocity_terms =
        exact_or_bound(root["velocity_terms"]) ? ModelBand::VelocityTerms::bound : ModelBand::VelocityTerms::exact;
  }
  return b;
}

}  // namespace

std::vector<double> ModelBand::b_q() const {
  std::vector<double> out = qdd;
  out.insert(out.end(), qd_products.begin(), qd_products.end());
  out.insert(out.end(), qd_squares.begin(), qd_squares.end());
  out.push_back(0.0);  // Q's last component is the constant 1: no estimation error
  return out;
}

std::vector<double> ModelBand::b_theta(const Eigen::VectorXd& theta_hat) const {
  const std::size_t np = static_cast<std::size_t>(theta_hat.size());
  if (!theta_is_relative) {
    if (theta_absolute.size() != np) {
      throw DescriptionError(file + ": B_theta.absolute: has " + std::to_string(theta_absolute.size()) +
                             " values for a model with " + std::to_string(np) + " base parameters");
    }
    return theta_absolute;
  }
  std::vector<double> out(np);
  for (std::size_t p = 0; p < np; ++p) out[p] = theta_relative * std::abs(theta_hat(static_cast<Eigen::Index>(p)));
  return out;
}

ModelBand load_model_band_string(const std::string& text, const std::string& file, const RobotDescription& robot,
                                 std::size_t base_parameters) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw DescriptionError(file + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  return parse(root, file, robot, base_parameters);
}

ModelBand load_model_band(const std::string& path, const RobotDescription& robot, std::size_t base_parameters) {
  std::ifstream in(path);
  if (!in) throw DescriptionError(path + ": cannot open the model band file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_model_band_string(ss.str(), path, robot, base_parameters);
}

std::string default_model_band_path(const std::string& robot_path) {
  const std::string ext = ".yaml";
  if (robot_path.size() <= ext.size() || robot_path.compare(robot_path.size() - ext.size(), ext.size(), ext) != 0) {
    return "";
  }
  return robot_path.substr(0, robot_path.size() - ext.size()) + "_model_band.yaml";
}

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

void write_model_band(std::ostream& out, const ModelBand& b, const std::vector<std::string>& comment_lines) {
  const auto list = [](const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + bound_text(v[k]);
    return s + "]";
  };
  std::string source = "\"";
  for (char c : b.source) {
    if (c == '"' || c == '\\') source += '\\';
    source += c;
  }
  source += "\"";
  const std::size_t n = b.qdd.size();
  for (const std::string& l : comment_lines) out << "# " << l << "\n";
  out << "format: tauguard-model-band-1\n";
  out << "robot: " << b.robot << "\n";
  out << "B_Q:\n";
  out << "  # rad/s^2, joints 1.." << n << "\n";
  out << "  qdd: " << list(b.qdd) << "\n";
  out << "  # rad^2/s^2, pairs (1,2) (1,3) ... (" << n - 1 << "," << n << ")\n";
  out << "  qd_products: " << list(b.qd_products) << "\n";
  out << "  # rad^2/s^2, joints 1.." << n << "\n";
  out << "  qd_squares: " << list(b.qd_squares) << "\n";
  out << "B_theta:\n";
  if (b.theta_is_relative) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", b.theta_relative);
    out << "  relative: " << buf << "\n";
  } else {
    out << "  absolute: " << list(b.theta_absolute) << "\n";
  }
  out << "cross_term: " << (b.cross_term == ModelBand::CrossTerm::bound ? "bound" : "exact") << "\n";
  out << "velocity_terms: " << (b.velocity_terms == ModelBand::VelocityTerms::bound ? "bound" : "exact") << "\n";
  out << "source: " << source << "\n";
}

}  // namespace tauguard::robot
