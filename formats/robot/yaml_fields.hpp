// A YAML node together with its path in the document, so that every error names the file,
// the line and the field ("lwr4.yaml:42: joints[3].link.mass: ...").
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "tauguard/formats/robot/description.hpp"

namespace tauguard::robot {

class Field {
 public:
  Field(YAML::Node node, std::string path, const std::string* file) : node_(node), path_(std::move(path)), file_(file) {}

  [[noreturn]] void fail(const std::string& what) const;
  bool has(const std::string& key) const;
  Field operator[](const std::string& key) const;  // required member
  Field at(std::size_t i) const;                   // sequence element
  std::size_t size() const;                        // sequence length (requires a sequence)
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  double number() const;
  std::string text() const;
  std::vector<double> numbers(std::size_t expected) const;
  // Fails on any key not in `allowed` (catches misspelt fields).
  void only_keys(std::initializer_list<const char*> allowed) const;
  // Exactly one of `a`, `b` must be present; returns the one that is.
  std::string one_of(const std::string& a, const std::string& b) const;
  const std::string& path() const { return path_; }
  Field with_path(std::string path) const { return Field(node_, std::move(path), file_); }

 private:
  YAML::Node node_;
  std::string path_;
  const std::string* file_;
};

}  // namespace tauguard::robot
