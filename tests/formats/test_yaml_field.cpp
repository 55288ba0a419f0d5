// formats/common/yaml_field: the one reader behind every YAML format. Each failure names the
// file, the line, the field's path and the value, in the same words whichever format it is,
// and is thrown as the format's own error type.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tauguard/formats/common/yaml_field.hpp"

namespace tauguard::formats {
namespace {

struct FormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const std::string kFile = "doc.yaml";

Field doc(const std::string& text) { return Field::document(YAML::Load(text), &kFile, raise_as<FormatError>); }

template <class Read>
std::string error_of(Read&& read) {
  try {
    read();
  } catch (const FormatError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong error type: ") + e.what();
  }
  return "no error";
}

TEST(YamlField, ReadsNumbersTextsAndListsWithTheirPaths) {
  const Field d = doc("a: 1.5\nb: [1, -2e-3, +4]\nc: {d: hello, e: 7}\n");
  EXPECT_EQ(d["a"].number(), 1.5);
  EXPECT_EQ(d["b"].numbers(), (std::vector<double>{1, -2e-3, 4}));
  EXPECT_EQ(d["c"]["d"].text(), "hello");
  EXPECT_EQ(d["c"]["e"].integer(), 7);
  EXPECT_EQ(d["b"].at(2).path(), "b[2]");
  EXPECT_EQ(d["c"]["d"].path(), "c.d");
  EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(d.has("a"));
  EXPECT_FALSE(d.has("z"));
}

TEST(YamlField, EveryFailureNamesFileLinePathAndValue) {
  const Field d = doc("a: heavy\nb: [1, .nan]\nc: {d: 1}\nn: 2.5\nboth: {x_deg: 1, x_rad: 2}\n");
  EXPECT_EQ(error_of([&] { d["a"].number(); }), "doc.yaml:1: a: expected a finite number, got 'heavy'");
  EXPECT_EQ(error_of([&] { d["b"].numbers(); }), "doc.yaml:2: b[1]: expected a finite number, got '.nan'");
  EXPECT_EQ(error_of([&] { d["b"].numbers(3); }), "doc.yaml:2: b: expected 3 numbers, got 2");
  EXPECT_EQ(error_of([&] { d["c"]["e"]; }), "doc.yaml:3: c: missing field 'e'");
  EXPECT_EQ(error_of([&] { d["c"].only_keys({"e", "f"}); }), "doc.yaml:3: c.d: unknown field 'd' (valid: e, f)");
  EXPECT_EQ(error_of([&] { d["n"].integer(); }), "doc.yaml:4: n: expected an integer, got '2.5'");
  EXPECT_EQ(error_of([&] { d["c"].at(0); }), "doc.yaml:3: c: expected a list");
  EXPECT_EQ(error_of([&] { d["b"].at(5); }), "doc.yaml:2: b: has no element 5");
  EXPECT_EQ(error_of([&] { d["c"].text(); }), "doc.yaml:3: c: expected a string");
  EXPECT_EQ(error_of([&] { d["both"].one_of("x_deg", "x_rad"); }), "doc.yaml:5: both: give either 'x_deg' or 'x_rad', not both");
  EXPECT_EQ(error_of([&] { d["c"].one_of("x_deg", "x_rad"); }), "doc.yaml:3: c: missing field 'x_deg' or 'x_rad'");
  EXPECT_EQ(error_of([&] { d["a"]["x"]; }), "doc.yaml:1: a: expected a mapping with the field 'x'");
}

// A key written without a value is given, and then reported as missing, not skipped unseen.
TEST(YamlField, AKeyWithoutAValueIsReportedNotSkipped) {
  const Field d = doc("tool:\nother: 1\n");
  EXPECT_TRUE(d.has("tool"));
  EXPECT_EQ(error_of([&] { d["tool"]; }), "doc.yaml:1: (document): missing field 'tool'");
}

TEST(YamlField, AFileThatCannotBeReadOrParsedIsTheFormatsError) {
  EXPECT_EQ(error_of([] { load_yaml_file("/nonexistent/x.yaml", "test file", raise_as<FormatError>); }),
            "/nonexistent/x.yaml: cannot read the test file");
}

}  // namespace
}  // namespace tauguard::formats
