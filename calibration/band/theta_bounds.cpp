#include "tauguard/calibration/band/theta_bounds.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "tauguard/formats/robot/description.hpp"
#include "tauguard/formats/robot/identified_parameters.hpp"

namespace tauguard::calibration::band {
namespace {

[[noreturn]] void fail(const std::string& file, const YAML::Node& at, const std::string& field, const std::string& what) {
  const int line = at.IsDefined() ? at.Mark().line + 1 : 0;
  throw ThetaBoundsError(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + field + ": " + what);
}

std::string text_of(const std::string& file, const YAML::Node& root, const char* field) {
  const YAML::Node n = root[field];
  if (!n.IsDefined()) fail(file, root, field, "missing");
  if (!n.IsScalar() || n.Scalar().empty()) fail(file, n, field, "expected a non-empty text");
  return n.Scalar();
}

double number_of(const std::string& file, const YAML::Node& n, const std::string& field) {
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(file, n, field, "expected a number, got '" + (n.IsScalar() ? n.Scalar() : std::string("a list or map")) + "'");
  }
  if (!std::isfinite(v)) fail(file, n, field, "must be finite, got " + n.Scalar());
  return v;
}

}  // namespace

// A tauguard-identification-1 file's bounds, in the model's order.
ThetaBounds identification_bounds(const std::string& path, const std::string& robot_name,
                                  const std::vector<std::string>& base_names) {
  robot::IdentifiedParameters id;
  try {
    id = robot::load_identified_parameters(path);
  } catch (const robot::DescriptionError& e) {
    throw ThetaBoundsError(e.what());
  }
  if (id.robot != robot_name) {
    throw ThetaBoundsError(path + ": robot: '" + id.robot + "' does not match the robot description's name '" +
                           robot_name + "'");
  }
  if (id.base.size() != base_names.size()) {
    throw ThetaBoundsError(path + ": base_parameters: " + std::to_string(id.base.size()) + " entries, the model has " +
                           std::to_string(base_names.size()) + " base parameters");
  }
  ThetaBounds b;
  b.file = path;
  b.robot = id.robot;
  for (std::size_t p = 0; p < id.base.size(); ++p) {
    if (id.base[p].name != base_names[p]) {
      throw ThetaBoundsError(path + ": base_parameters[" + std::to_string(p) + "].name: '" + id.base[p].name +
                             "', expected '" + base_names[p] + "'");
    }
    b.half_width.push_back(id.base[p].bound);
  }
  b.source = "the bounds of tauguard-identify's " + id.fit.method + " fit (" + id.torque + " torque) in " + path;
  return b;
}

ThetaBounds load_theta_bounds(const std::string& path, const std::string& robot_name,
                              const std::vector<std::string>& base_names) {
  const std::size_t base_parameters = base_names.size();
  if (!std::filesystem::exists(path)) throw ThetaBoundsError(path + ": no such file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ThetaBoundsError(path + ":" + std::to_string(e.mark.line + 1) + ": not YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ThetaBoundsError(path + ": expected a map of fields");
  if (root["format"].IsDefined() && root["format"].IsScalar() && root["format"].Scalar() == "tauguard-identification-1") {
    return identification_bounds(path, robot_name, base_names);
  }
  const std::set<std::string> known = {"format", "robot", "confidence", "half_width", "source"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key)) fail(path, kv.first, key, "unknown field");
  }
  ThetaBounds b;
  b.file = path;
  const std::string format = text_of(path, root, "format");
  if (format != "tauguard-theta-bounds-1") {
    fail(path, root["format"], "format",
         "expected 'tauguard-theta-bounds-1' (or tauguard-identification-1), got '" + format + "'");
  }
  b.robot = text_of(path, root, "robot");
  if (b.robot != robot_name) {
    fail(path, root["robot"], "robot", "'" + b.robot + "' does not match the robot description's name '" + robot_name + "'");
  }
  if (root["confidence"].IsDefined()) {
    b.confidence = number_of(path, root["confidence"], "confidence");
    if (!(b.confidence > 0 && b.confidence < 1)) {
      fail(path, root["confidence"], "confidence", "must be in (0, 1), got " + root["confidence"].Scalar());
    }
  }
  const YAML::Node hw = root["half_width"];
  if (!hw.IsDefined()) fail(path, root, "half_width", "missing");
  if (!hw.IsSequence() || hw.size() != base_parameters) {
    fail(path, hw, "half_width",
         "expected a list of " + std::to_string(base_parameters) + " (one per base parameter), got " +
             (hw.IsSequence() ? "a list of " + std::to_string(hw.size()) : std::string("no list")));
  }
  for (std::size_t p = 0; p < hw.size(); ++p) {
    const std::string field = "half_width[" + std::to_string(p) + "]";
    const double v = number_of(path, hw[p], field);
    if (v < 0) fail(path, hw[p], field, "a half-width must be >= 0, got " + hw[p].Scalar());
    b.half_width.push_back(v);
  }
  b.source = text_of(path, root, "source");
  return b;
}

}  // namespace tauguard::calibration::band
