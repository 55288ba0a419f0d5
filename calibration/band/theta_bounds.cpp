#include "tauguard/calibration/band/theta_bounds.hpp"

#include <cmath>
#include <filesystem>

#include "tauguard/formats/common/yaml_field.hpp"
#include "tauguard/formats/robot/description.hpp"
#include "tauguard/formats/robot/identified_parameters.hpp"

namespace tauguard::calibration::band {
namespace {

using formats::Field;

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
  const Field root = Field::document(formats::load_yaml_file(path, "theta bounds file", formats::raise_as<ThetaBoundsError>),
                                     &path, formats::raise_as<ThetaBoundsError>);
  if (!root.is_map()) root.fail("expected a map of fields");
  if (root.has("format") && root["format"].is_scalar() && root["format"].text() == "tauguard-identification-1") {
    return identification_bounds(path, robot_name, base_names);
  }
  root.only_keys({"format", "robot", "confidence", "half_width", "source"});
  ThetaBounds b;
  b.file = path;
  const std::string format = root["format"].text();
  if (format != "tauguard-theta-bounds-1") {
    root["format"].fail("expected 'tauguard-theta-bounds-1' (or tauguard-identification-1), got '" + format + "'");
  }
  b.robot = root["robot"].text();
  if (b.robot != robot_name) {
    root["robot"].fail("'" + b.robot + "' does not match the robot description's name '" + robot_name + "'");
  }
  if (root.has("confidence")) {
    b.confidence = root["confidence"].number();
    if (!(b.confidence > 0 && b.confidence < 1)) root["confidence"].fail("must be in (0, 1), got " + root["confidence"].text());
  }
  const Field hw = root["half_width"];
  if (!hw.is_sequence() || hw.size() != base_parameters) {
    hw.fail("expected a list of " + std::to_string(base_parameters) + " (one per base parameter), got " +
            (hw.is_sequence() ? "a list of " + std::to_string(hw.size()) : std::string("no list")));
  }
  for (std::size_t p = 0; p < hw.size(); ++p) {
    const double v = hw.at(p).number();
    if (v < 0) hw.at(p).fail("a half-width must be >= 0, got " + hw.at(p).text());
    b.half_width.push_back(v);
  }
  b.source = root["source"].text();
  if (b.source.empty()) root["source"].fail("expected a non-empty text");
  return b;
}

}  // namespace tauguard::calibration::band
