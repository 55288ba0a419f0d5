// The build generates every robot's files from its description, model band and detector
// file (toolchain/cmake/TauguardRobots.cmake), so they cannot drift from their sources as
// long as the generator's output depends on every input: these tests show it does (a
// changed mass, a changed band), and the generator_check_* ctest entries run tauguard-gen
// --check on the build's own files.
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

}  // namespace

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

