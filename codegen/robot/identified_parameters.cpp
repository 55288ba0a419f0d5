#include "robot/identified_parameters.hpp"

#include <fstream>
#include <sstream>

#include "robot/description.hpp"
#include "robot/yaml_fields.hpp"

namespace tauguard::robot {
namespace {

constexpr const char* kFormat = "tauguard-identification-1";

IdentifiedParameter estimate(const Field& f, std::string name) {
  IdentifiedParameter p;
  p.name = std::move(name);
  p.value = f["value"].number();
  p.bound = f["bound"].number();
  if (p.bound < 0) f["bound"].fail("a bound must be >= 0, got " + f["bound"].text());
  if (f.has("significant")) {
    const std::string s = f["significant"].text();
    if (s != "true" && s != "false") f["significant"].fail("must be true or false, got '" + s + "'");
    p.significant = s == "true";
  }
  return p;
}

IdentifiedParameters parse(const YAML::Node& node, const std::string& file) {
  if (!node.IsMap()) throw DescriptionError(file + ": not a tauguard-identification-1 file (not a YAML mapping)");
  const Field root(node, "", &file);
  // elasticity (eq. 2.12's D / K per joint) is a property of the drive, not of the rigid-body
  // model the generator emits: accepted and not used.
  root.only_keys({"format", "robot", "sources", "torque", "fit", "base_parameters", "friction", "elasticity"});
  const std::string format = root["format"].text();
  if (format != kFormat) root["format"].fail("unsupported format '" + format + "' (expected " + kFormat + ")");
  IdentifiedParameters out;
  out.file = file;
  out.robot = root["robot"].text();
  out.torque = root["torque"].text();
  if (out.torque != "sensor" && out.torque != "commanded" && out.torque != "mass_matrix") {
    root["torque"].fail("expected sensor, commanded or mass_matrix, got '" + out.torque + "'");
  }
  out.method = root["fit"]["method"].text();
  const Field bp = root["base_parameters"];
  if (bp.size() == 0) bp.fail("no base parameters");
  for (std::size_t i = 0; i < bp.size(); ++i) {
    const Field e = bp.at(i);
    e.only_keys({"name", "value", "standard_error", "bound", "significant"});
    out.base.push_back(estimate(e, e["name"].text()));
  }
  if (root.has("friction")) {
    const Field fr = root["friction"];
    for (std::size_t i = 0; i < fr.size(); ++i) {
      const Field e = fr.at(i);
      e.only_keys({"joint", "coulomb_positive", "coulomb_negative", "viscous"});
      const double j = e["joint"].number();
      if (j < 1 || j > 64 || j != static_cast<int>(j)) e["joint"].fail("a joint number >= 1, got " + e["joint"].text());
      const auto u = static_cast<std::size_t>(j) - 1;
      if (out.friction.size() <= u) out.friction.resize(u + 1);
      IdentifiedFriction& f = out.friction[u];
      if (f.any()) e["joint"].fail("joint " + e["joint"].text() + " twice");
      if (e.has("coulomb_positive")) f.coulomb_positive = estimate(e["coulomb_positive"], "");
      if (e.has("coulomb_negative")) f.coulomb_negative = estimate(e["coulomb_negative"], "");
      if (e.has("viscous")) f.viscous = estimate(e["viscous"], "");
    }
  }
  return out;
}

}  // namespace

IdentifiedParameters load_identified_parameters_string(const std::string& text, const std::string& file) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw DescriptionError(file + ": not valid YAML: " + e.what());
  }
  return parse(doc, file);
}

IdentifiedParameters load_identified_parameters(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DescriptionError(path + ": cannot open the parameter file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_identified_parameters_string(ss.str(), path);
}

}  // namespace tauguard::robot
