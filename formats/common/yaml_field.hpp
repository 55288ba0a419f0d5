// Reading a YAML document field by field, so that every error names the file, the line, the
// field's path and the value alike in every format ("lwr4.yaml:42: joints[3].link.mass:
// expected a finite number, got 'heavy'"). The one implementation behind the robot, model
// band, identified-parameter, trajectory, calibration, theta-bounds, scene and campaign
// readers; each gives the exception type its callers catch.
#pragma once

#include <yaml-cpp/yaml.h>

#include <exception>
#include <initializer_list>
#include <string>
#include <vector>

namespace tauguard::formats {

// How a reader reports a failure: the format's own error, made from the whole message.
using Raise = std::exception_ptr (*)(const std::string& message);
template <class Error>
std::exception_ptr raise_as(const std::string& message) {
  return std::make_exception_ptr(Error(message));
}

class Field {
 public:
  // The document of `file` (which must outlive the fields), failures thrown through `raise`.
  Field(YAML::Node node, std::string path, const std::string* file, Raise raise)
      : node_(node), path_(std::move(path)), file_(file), raise_(raise) {}
  static Field document(YAML::Node doc, const std::string* file, Raise raise) { return Field(doc, "", file, raise); }

  // "file:line: path: what" (the line of this node when the parser knows it).
  [[noreturn]] void fail(const std::string& what) const;

  bool has(const std::string& key) const;             // the key is written
  Field operator[](const std::string& key) const;     // a required member
  Field at(std::size_t i) const;                      // a sequence element
  std::size_t size() const;                           // a sequence's length
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  double number() const;          // a finite number
  long integer() const;           // a whole number written as such ("3", not "3.5")
  std::string text() const;       // a scalar as written
  std::vector<double> numbers() const;                      // a list of finite numbers
  std::vector<double> numbers(std::size_t expected) const;  // ... of this length

  // Fails on the first key not in `valid` (a misspelt field is an error, not ignored).
  void only_keys(std::initializer_list<const char*> valid) const;
  void only_keys(const std::vector<std::string>& valid) const;
  // The map's keys in file order.
  std::vector<std::string> keys() const;
  // Exactly one of `a`, `b` present; returns the one that is.
  std::string one_of(const std::string& a, const std::string& b) const;

  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  Field with_path(std::string path) const { return Field(node_, std::move(path), file_, raise_); }
  const YAML::Node& node() const { return node_; }

 private:
  std::string child_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  YAML::Node node_;
  std::string path_;
  const std::string* file_;
  Raise raise_;
};

// The document of a YAML file; "file: cannot read the <what>" or "file: not valid YAML: ..."
// through `raise` when it cannot be had.
YAML::Node load_yaml_file(const std::string& path, const char* what, Raise raise);

}  // namespace tauguard::formats
