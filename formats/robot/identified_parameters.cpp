#include "tauguard/formats/robot/identified_parameters.hpp"

#include <fstream>
#include <stdexcept>
#include <type_traits>
#include <sstream>

#include "tauguard/formats/robot/description.hpp"
#include "tauguard/formats/common/yaml_field.hpp"

namespace tauguard::robot {
namespace {

using formats::Field;

constexpr const char* kFormat = "tauguard-identification-1";

IdentifiedParameter estimate(const Field& f, std::string name) {
  IdentifiedParameter p;
  p.name = std::move(name);
  p.value = f["value"].number();
  if (f.has("standard_error")) p.standard_error = f["standard_error"].number();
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
  const Field root(node, "", &file, formats::raise_as<DescriptionError>);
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
  if (root.has("sources")) {
    const Field src = root["sources"];
    for (std::size_t i = 0; i < src.size(); ++i) out.sources.push_back(src.at(i).text());
  }
  const Field fit = root["fit"];
  out.fit.method = fit["method"].text();
  const auto stat = [&](const char* key, auto& value) {
    if (fit.has(key)) value = static_cast<std::remove_reference_t<decltype(value)>>(fit[key].number());
  };
  stat("equations", out.fit.equations);
  stat("iterations", out.fit.iterations);
  stat("t_threshold", out.fit.t_threshold);
  stat("weight_threshold_percent", out.fit.weight_threshold_percent);
  stat("residual_sigma", out.fit.residual_sigma);
  stat("r_squared", out.fit.r_squared);
  stat("condition_number", out.fit.condition_number);
  stat("confidence_sigmas", out.fit.confidence_sigmas);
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
  if (root.has("elasticity")) {
    const Field el = root["elasticity"];
    for (std::size_t i = 0; i < el.size(); ++i) {
      const Field e = el.at(i);
      e.only_keys({"joint", "damping_over_stiffness"});
      const double j = e["joint"].number();
      if (j != static_cast<double>(i + 1)) e["joint"].fail("expected joint " + std::to_string(i + 1) + " (in order), got " + e["joint"].text());
      out.elasticity.push_back(estimate(e["damping_over_stiffness"], ""));
    }
  }
  return out;
}

void value_entry(YAML::Emitter& y, const IdentifiedParameter& p) {
  y << YAML::Key << "value" << YAML::Value << p.value;
  y << YAML::Key << "standard_error" << YAML::Value << p.standard_error;
  y << YAML::Key << "bound" << YAML::Value << p.bound;
  y << YAML::Key << "significant" << YAML::Value << p.significant;
}

}  // namespace

std::string identified_parameters_yaml(const IdentifiedParameters& p) {
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::BeginMap;
  y << YAML::Key << "format" << YAML::Value << kFormat;
  y << YAML::Key << "robot" << YAML::Value << p.robot;
  y << YAML::Key << "sources" << YAML::Value << YAML::Flow << p.sources;
  y << YAML::Key << "torque" << YAML::Value << p.torque;
  y << YAML::Key << "fit" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "method" << YAML::Value << p.fit.method;
  y << YAML::Key << "equations" << YAML::Value << p.fit.equations;
  y << YAML::Key << "iterations" << YAML::Value << p.fit.iterations;
  y << YAML::Key << "t_threshold" << YAML::Value << p.fit.t_threshold;
  y << YAML::Key << "weight_threshold_percent" << YAML::Value << p.fit.weight_threshold_percent;
  y << YAML::Key << "residual_sigma" << YAML::Value << p.fit.residual_sigma;
  y << YAML::Key << "r_squared" << YAML::Value << p.fit.r_squared;
  y << YAML::Key << "condition_number" << YAML::Value << p.fit.condition_number;
  y << YAML::Key << "confidence_sigmas" << YAML::Value << p.fit.confidence_sigmas;
  y << YAML::EndMap;
  y << YAML::Key << "base_parameters" << YAML::Value << YAML::BeginSeq;
  for (const IdentifiedParameter& b : p.base) {
    y << YAML::BeginMap << YAML::Key << "name" << YAML::Value << b.name;
    value_entry(y, b);
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
  y << YAML::Key << "friction" << YAML::Value << YAML::BeginSeq;
  for (std::size_t j = 0; j < p.friction.size(); ++j) {
    const IdentifiedFriction& f = p.friction[j];
    y << YAML::BeginMap << YAML::Key << "joint" << YAML::Value << static_cast<int>(j) + 1;
    const std::pair<const char*, const std::optional<IdentifiedParameter>*> kinds[] = {
        {"coulomb_positive", &f.coulomb_positive}, {"coulomb_negative", &f.coulomb_negative}, {"viscous", &f.viscous}};
    for (const auto& [key, term] : kinds) {
      if (!*term) continue;
      y << YAML::Key << key << YAML::Value << YAML::BeginMap;
      value_entry(y, **term);
      y << YAML::EndMap;
    }
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
  if (!p.elasticity.empty()) {
    y << YAML::Key << "elasticity" << YAML::Value << YAML::BeginSeq;
    for (std::size_t j = 0; j < p.elasticity.size(); ++j) {
      y << YAML::BeginMap << YAML::Key << "joint" << YAML::Value << static_cast<int>(j) + 1;
      y << YAML::Key << "damping_over_stiffness" << YAML::Value << YAML::BeginMap;
      value_entry(y, p.elasticity[j]);
      y << YAML::EndMap << YAML::EndMap;
    }
    y << YAML::EndSeq;
  }
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

void save_identified_parameters(const std::string& path, const IdentifiedParameters& p) {
  const std::string text = identified_parameters_yaml(p);
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the parameter file");
  out << text;
  if (!out) throw std::runtime_error(path + ": writing the parameter file failed");
}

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
