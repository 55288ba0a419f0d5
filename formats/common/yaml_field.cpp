#include "tauguard/formats/common/yaml_field.hpp"

#include <algorithm>
#include <cmath>

namespace tauguard::formats {

void Field::fail(const std::string& what) const {
  std::string where = *file_;
  const YAML::Mark m = node_.Mark();
  if (m.line >= 0) where += ":" + std::to_string(m.line + 1);
  std::rethrow_exception(raise_(where + ": " + (path_.empty() ? std::string("(document)") : path_) + ": " + what));
}

// A key written with no value counts as given, so that operator[] then reports it as missing
// rather than the key being skipped unseen.
bool Field::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

Field Field::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a mapping with the field '" + key + "'");
  const YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) fail("missing field '" + key + "'");
  return Field(child, child_path(key), file_, raise_);
}

Field Field::at(std::size_t i) const {
  if (!node_.IsSequence()) fail("expected a list");
  if (i >= node_.size()) fail("has no element " + std::to_string(i));
  return Field(node_[i], path_ + "[" + std::to_string(i) + "]", file_, raise_);
}

std::size_t Field::size() const {
  if (!node_.IsSequence()) fail("expected a list");
  return node_.size();
}

double Field::number() const {
  if (!node_.IsScalar()) fail("expected a number");
  double v = 0;
  if (!YAML::convert<double>::decode(node_, v) || !std::isfinite(v)) {
    fail("expected a finite number, got '" + node_.Scalar() + "'");
  }
  return v;
}

long Field::integer() const {
  const double v = number();
  if (v != std::floor(v) || std::abs(v) > 1e15) fail("expected an integer, got '" + node_.Scalar() + "'");
  return static_cast<long>(v);
}

std::string Field::text() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::vector<double> Field::numbers() const {
  std::vector<double> out;
  for (std::size_t i = 0, n = size(); i < n; ++i) out.push_back(at(i).number());
  return out;
}

std::vector<double> Field::numbers(std::size_t expected) const {
  if (!node_.IsSequence()) fail("expected a list of " + std::to_string(expected) + " numbers");
  if (node_.size() != expected) {
    fail("expected " + std::to_string(expected) + " numbers, got " + std::to_string(node_.size()));
  }
  return numbers();
}

void Field::only_keys(std::initializer_list<const char*> valid) const {
  only_keys(std::vector<std::string>(valid.begin(), valid.end()));
}

void Field::only_keys(const std::vector<std::string>& valid) const {
  if (!node_.IsMap()) fail("expected a mapping");
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
    std::string list;
    for (const std::string& v : valid) list += (list.empty() ? "" : ", ") + v;
    Field(kv.first, child_path(key), file_, raise_).fail("unknown field '" + key + "' (valid: " + list + ")");
  }
}

std::vector<std::string> Field::keys() const {
  if (!node_.IsMap()) fail("expected a mapping");
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.Scalar());
  return out;
}

std::string Field::one_of(const std::string& a, const std::string& b) const {
  const bool ha = has(a), hb = has(b);
  if (ha && hb) fail("give either '" + a + "' or '" + b + "', not both");
  if (!ha && !hb) fail("missing field '" + a + "' or '" + b + "'");
  return ha ? a : b;
}

YAML::Node load_yaml_file(const std::string& path, const char* what, Raise raise) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    std::rethrow_exception(raise(path + ": cannot read the " + what));
  } catch (const YAML::Exception& e) {
    std::rethrow_exception(raise(path + ": not valid YAML: " + e.what()));
  }
}

}  // namespace tauguard::formats
