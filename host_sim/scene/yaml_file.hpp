// Reading the scene layer's YAML files (scenes, campaigns): one place for how a file that
// cannot be read or parsed is reported, and for the checks of numeric fields, so that every
// message names the file, the line, the field and the value alike.
#pragma once

#include <string>

#include "tauguard/formats/common/yaml_field.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"

namespace tauguard::sim::yaml_file {

// parse(doc, path) on the file's document; a file that cannot be read or parsed is a SceneError.
template <class Parse>
auto parse(const std::string& path, const char* what, Parse&& parse_document) {
  return parse_document(formats::load_yaml_file(path, what, formats::raise_as<SceneError>), path);
}

inline double positive(const formats::Field& f) {
  const double v = f.number();
  if (!(v > 0)) f.fail("must be > 0, got " + f.text());
  return v;
}

inline double non_negative(const formats::Field& f) {
  const double v = f.number();
  if (!(v >= 0)) f.fail("must be >= 0, got " + f.text());
  return v;
}

}  // namespace tauguard::sim::yaml_file
