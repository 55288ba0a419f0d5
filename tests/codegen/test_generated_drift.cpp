// The checked-in generated files must be exactly what the generator makes from the robot
// descriptions now: a change to a description or to the generator without regenerating
// fails here (and in the generator_check_* ctest entries, which run tauguard-gen --check).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "dynamics/derived_model.hpp"
#include "emit/fixed_model_files.hpp"
#include "emit/model_files.hpp"
#include "robot/load.hpp"
#include "support/robots.hpp"

using namespace tauguard;

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class GeneratedDrift : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(GeneratedDrift, CheckedInFilesEqualFreshOutput) {
  const std::string name = GetParam();
  const std::string input = "robots/" + name + ".yaml";
  const auto model = dynamics::derive(robot::load_yaml(test::source_path(input)));
  emit::Provenance p;
  p.input_label = input;
  p.input_digest = emit::fnv1a64_hex(read(test::source_path(input)));
  p.command = "tauguard-gen --robot " + input +
              " --out firmware/generated (all robots: cmake --build --preset release --target regenerate)";
  const auto files = emit::emit_model_files(model, p);
  const std::string dir = test::source_path("firmware/generated/" + name + "/");
  EXPECT_TRUE(read(dir + files.header_name) == files.header)
      << dir << files.header_name << " is stale: cmake --build --preset release --target regenerate";
  EXPECT_TRUE(read(dir + files.source_name) == files.source)
      << dir << files.source_name << " is stale: cmake --build --preset release --target regenerate";
  for (const auto& [file, text] : emit::emit_fixed_model_files(model, p).files) {
    EXPECT_TRUE(read(dir + file) == text) << dir << file << " is stale: cmake --build --preset release --target regenerate";
  }
}

TEST(GeneratedDrift, ChangedInputChangesTheOutput) {
  // The check can fail: a perturbed mass must give different code.
  auto robot = robot::load_yaml(test::source_path("robots/puma560.yaml"));
  emit::Provenance p{"robots/puma560.yaml", "x", "y"};
  const auto before = emit::emit_model_files(dynamics::derive(robot), p);
  robot.links[2].mass *= 1.01;
  const auto after = emit::emit_model_files(dynamics::derive(robot), p);
  EXPECT_NE(before.source, after.source);
  EXPECT_NE(before.header, after.header);
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, GeneratedDrift, ::testing::Values("lwr4", "lwr4_zero_pattern", "puma560"));
