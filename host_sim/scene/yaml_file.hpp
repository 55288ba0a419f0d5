// Reading the scene layer's YAML files (scenes, campaigns): one place for how a file that
// cannot be read or parsed is reported, and for the checks of numeric fields, so that every
// message names the file, the line, the field and the value alike.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "tauguard/formats/robot/yaml_fields.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"

namespace tauguard::sim::yaml_file {

// parse(doc, path) on the file's document; read and field errors become SceneError.
template <class Parse>
auto parse(const std::string& path, const char* what, Parse&& parse_document) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw SceneError(path + ": cannot read the " + what);
  } catch (const YAML::Exception& e) {
    throw SceneError(path + ": not valid YAML: " + e.what());
  }
  try {
    return parse_document(doc, path);
  } catch (const robot::DescriptionError& e) {
    throw SceneError(e.what());
  }
}

inline double positive(const robot::Field& f) {
  const double v = f.number();
  if (!(v > 0)) f.fail("must be > 0, got " + f.text());
  return v;
}

inline double non_negative(const robot::Field& f) {
  const double v = f.number();
  if (!(v >= 0)) f.fail("must be >= 0, got " + f.text());
  return v;
}

}  // namespace tauguard::sim::yaml_file
