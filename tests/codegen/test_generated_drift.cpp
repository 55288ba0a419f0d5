// The checked-in generated files must be exactly what the generator makes from the robot
// descriptions and their model band files now: a change to either or to the generator
// without regenerating fails here (and in the generator_check_* ctest entries, which run
// tauguard-gen --check).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/codegen/dynamics/model_band.hpp"
#include "tauguard/codegen/emit/fixed_model_files.hpp"
#include "tauguard/codegen/emit/model_files.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/formats/robot/model_band.hpp"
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
  const std::string band = "robots/" + name + "_model_band.yaml";  // every shipped robot has one
  const auto robot = robot::load_yaml(test::source_path(input));
  auto model = dynamics::derive(robot);
  dynamics::add_model_band(model, robot::load_model_band(test::source_path(band), robot, model.base.independent.size()));
  emit::Provenance p;
  p.input_label = input;
  p.input_digest = emit::fnv1a64_hex(read(test::source_path(input)));
  p.band_label = band;
  p.band_digest = emit::fnv1a64_hex(read(test::source_path(band)));
  p.command = emit::regenerate_command(input, band, "firmware/generated");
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
  emit::Provenance p{"robots/puma560.yaml", "x", "y", "", "", "", ""};
  const auto before = emit::emit_model_files(dynamics::derive(robot), p);
  robot.links[2].mass *= 1.01;
  const auto after = emit::emit_model_files(dynamics::derive(robot), p);
  EXPECT_NE(before.source, after.source);
  EXPECT_NE(before.header, after.header);
}

TEST(GeneratedDrift, ChangedModelBandChangesTheOutput) {
  // A band file with other numbers gives other constants, and other bytes another digest.
  const auto robot = robot::load_yaml(test::source_path("robots/puma560.yaml"));
  const std::string path = test::source_path("robots/puma560_model_band.yaml");
  std::string text = read(path);
  auto emit_with = [&](const std::string& band_text) {
    auto m = dynamics::derive(robot);
    dynamics::add_model_band(m, robot::load_model_band_string(band_text, path, robot, m.base.independent.size()));
    emit::Provenance p{"robots/puma560.yaml", "x", "y", "robots/puma560_model_band.yaml",
                       emit::fnv1a64_hex(band_text), "", ""};
    return std::make_pair(emit::emit_model_files(m, p), emit::emit_fixed_model_files(m, p));
  };
  const auto before = emit_with(text);
  const auto at = text.find("relative: 0.15");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "relative: 0.16");
  const auto after = emit_with(text);
  EXPECT_NE(before.first.source, after.first.source);
  EXPECT_NE(before.first.header, after.first.header);
  EXPECT_NE(before.second.files[1].second, after.second.files[1].second);  // the _fx.cpp
  // The banner names the band file with its digest.
  EXPECT_NE(before.first.header.find("// Model band: robots/puma560_model_band.yaml (FNV-1a 64: " +
                                     emit::fnv1a64_hex(read(path)) + ")"),
            std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, GeneratedDrift, ::testing::Values("lwr4", "lwr4_zero_pattern", "puma560", "puma560_shaft"));
