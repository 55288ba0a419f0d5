#include "tauguard/formats/robot/yaml_fields.hpp"

#include <cmath>

namespace tauguard::robot {

void Field::fail(const std::string& what) const {
  std::string where = *file_;
  const YAML::Mark m = node_.Mark();
  if (m.line >= 0) where += ":" + std::to_string(m.line + 1);
  throw DescriptionError(where + ": " + (path_.empty() ? std::string("(document)") : path_) + ": " + what);
}

bool Field::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

Field Field::operator[](const std::string& key) const {
  const std::string sub = path_.empty() ? key : path_ + "." + key;
  if (!node_.IsMap()) fail("expected a mapping with the field '" + key + "'");
  YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) fail("missing field '" + key + "'");
  return Field(child, sub, file_);
}

Field Field::at(std::size_t i) const {
  if (!node_.IsSequence()) fail("expected a list");
  if (i >= node_.size()) fail("has no element " + std::to_string(i));
  return Field(node_[i], path_ + "[" + std::to_string(i) + "]", file_);
}

std::size_t Field::size() const {
  if (!node_.IsSequence()) fail("expected a list");
  return node_.size();
}

double Field::number() const {
  if (!node_.IsScalar()) fail("expected a number");
  double v = 0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail("not a finite number: '" + node_.Scalar() + "'");
  return v;
}

std::string Field::text() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::vector<double> Field::numbers(std::size_t expected) const {
  if (!node_.IsSequence()) fail("expected a list of " + std::to_string(expected) + " numbers");
  if (node_.size() != expected) {
    fail("expected " + std::to_string(expected) + " numbers, got " + std::to_string(node_.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < expected; ++i) out.push_back(at(i).number());
  return out;
}

void Field::only_keys(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail("expected a mapping");
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    bool ok = false;
    std::string list;
    for (const char* a : allowed) {
      ok = ok || key == a;
      list += list.empty() ? a : std::string(", ") + a;
    }
    if (!ok) Field(kv.first, path_, file_).fail("unknown field '" + key + "' (allowed: " + list + ")");
  }
}

std::string Field::one_of(const std::string& a, const std::string& b) const {
  const bool ha = has(a), hb = has(b);
  if (ha && hb) fail("give either '" + a + "' or '" + b + "', not both");
  if (!ha && !hb) fail("missing field '" + a + "' (or '" + b + "')");
  return ha ? a : b;
}

}  // namespace tauguard::robot
