// The velocity-based part of the calibration file (docs/calibration.md): the new keys round
// trip bit for bit, files written before them still load and change nothing velocity-based,
// bad tables are refused naming the field, apply_calibration sets the tables and the bin
// layout, and the emitted header (generated at build time from
// data/lwr4_velocity_calibration.yaml) applies exactly the tables the file applies.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "lwr4/lwr4_detector.hpp"
#include "puma560/puma560_detector.hpp"
#include "tauguard/formats/calibration/calibration.hpp"
#include "tauguard/formats/calibration/calibration_apply.hpp"
#include "lwr4_velocity_calibration.hpp"
#include "support/test_files.hpp"

namespace tauguard::calibration {
namespace {

namespace det = ::tauguard::detector;
namespace gen = ::tauguard::calibration::generated::lwr4;

std::string temp_path(const std::string& name) { return tauguard::test::output_path("calibration_velocity_file", name); }

void write(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
}

std::string error_of(const std::string& text) {
  const std::string path = temp_path("bad.yaml");
  write(path, text);
  try {
    load_calibration(path);
  } catch (const CalibrationError& e) {
    return e.what();
  }
  return "(no error)";
}

// By the compiler, as the MCU build takes it.
constexpr det::Parameters<7> kCalibrated = gen::apply(det::robots::lwr4::kDefaults);
static_assert(gen::fitted_for(det::robots::lwr4::kDefaults));
static_assert(kCalibrated.velocity_bins == 9);
static_assert(kCalibrated.velocity_table[0].model_error[4] == 0.30000000000000004);

TEST(CalibrationVelocityFile, EmittedHeaderAppliesTheSameTablesAsTheFile) {
  const Calibration c = load_calibration(TAUGUARD_CAL_VELOCITY_FIXTURE);
  auto p = std::make_unique<det::Parameters<7>>(det::robots::lwr4::kDefaults);
  apply_calibration(c, "lwr4", *p);
  check_calibration_matches(c, *p);
  EXPECT_EQ(kCalibrated.velocity_bin_width, p->velocity_bin_width);
  EXPECT_EQ(kCalibrated.velocity_bins, p->velocity_bins);
  for (int j = 0; j < 7; ++j) {
    EXPECT_EQ(kCalibrated.velocity_gamma[j], p->velocity_gamma[j]) << j;
    EXPECT_EQ(kCalibrated.velocity_sensor_gamma[j], p->velocity_sensor_gamma[j]) << j;
    for (int b = 0; b < det::kMaxVelocityBins; ++b) {
      for (const auto table : {&det::Parameters<7>::velocity_table, &det::Parameters<7>::velocity_sensor_table}) {
        EXPECT_EQ((kCalibrated.*table)[j].model_error[b], ((*p).*table)[j].model_error[b]) << j << " " << b;
        EXPECT_EQ((kCalibrated.*table)[j].lower[b], ((*p).*table)[j].lower[b]) << j << " " << b;
        EXPECT_EQ((kCalibrated.*table)[j].upper[b], ((*p).*table)[j].upper[b]) << j << " " << b;
      }
    }
  }
  // The file's values where it has them, the defaults' elsewhere.
  EXPECT_EQ(p->velocity_bins, 9);
  EXPECT_EQ(p->velocity_gamma[0], 0.0021);
  EXPECT_EQ(p->velocity_sensor_gamma[0], -0.0054);
  EXPECT_EQ(p->velocity_sensor_table[0].upper[4], 0.75);
  EXPECT_EQ(p->velocity_gamma[1], 5.06e-4);
  EXPECT_EQ(p->velocity_table[1].upper[4], 0.0);  // gamma only: the table stays the defaults'
  EXPECT_EQ(p->velocity_sensor_gamma[3], det::robots::lwr4::kDefaults.velocity_sensor_gamma[3]);
  EXPECT_EQ(p->velocity_sensor_table[3].model_error[8], 3.0);
  EXPECT_EQ(p->velocity_gamma[2], det::robots::lwr4::kDefaults.velocity_gamma[2]);
  EXPECT_EQ(p->constant_beta[0], 1.25);
}

TEST(CalibrationVelocityFile, RoundTripWithTheNewKeys) {
  Calibration c;
  c.robot = "lwr4";
  c.control_period_s = 0.001;
  c.observer_gain = std::vector<double>(7, 20.0);
  c.margin = 0.1;
  c.velocity_bins = VelocityBins{0.06, 129};
  c.joints.resize(7);
  FamilyCalibration::Table v;
  for (int b = 0; b < 129; ++b) {
    v.model_error.push_back(std::sin(b) / 7);
    v.lower.push_back(-1 - b / 1000.0 - 1e-17 * b);
    v.upper.push_back(1 + std::sqrt(b) / 3);
  }
  c.joints[1].set_number("velocity", "gamma", 1.0 / 3);
  c.joints[1].set_table("velocity", v);
  c.joints[1].set_table("velocity_sensor", v);  // a table without its gamma: the defaults' gamma stays
  c.joints[5].set_number("velocity", "gamma", -0.0592);
  const std::string path = temp_path("round_trip.yaml");
  save_calibration(path, c);
  const Calibration back = load_calibration(path);
  ASSERT_TRUE(back.velocity_bins.has_value());
  EXPECT_EQ(back.velocity_bins->width, 0.06);
  EXPECT_EQ(back.velocity_bins->count, 129);
  ASSERT_NE(back.joints[1].table("velocity"), nullptr);
  EXPECT_EQ(back.joints[1].number("velocity", "gamma"), 1.0 / 3);
  EXPECT_EQ(back.joints[1].table("velocity")->model_error, c.joints[1].table("velocity")->model_error);
  EXPECT_EQ(back.joints[1].table("velocity")->lower, c.joints[1].table("velocity")->lower);
  EXPECT_EQ(back.joints[1].table("velocity")->upper, c.joints[1].table("velocity")->upper);
  ASSERT_NE(back.joints[1].table("velocity_sensor"), nullptr);
  EXPECT_FALSE(back.joints[1].number("velocity_sensor", "gamma").has_value());
  EXPECT_EQ(back.joints[1].table("velocity_sensor")->upper, c.joints[1].table("velocity_sensor")->upper);
  ASSERT_TRUE(back.joints[5].has("velocity"));
  EXPECT_EQ(*back.joints[5].number("velocity", "gamma"), -0.0592);
  EXPECT_EQ(back.joints[5].table("velocity"), nullptr);
  EXPECT_FALSE(back.joints[0].has("velocity"));
  EXPECT_EQ(calibration_yaml(back), calibration_yaml(c));  // and the text is stable
}

TEST(CalibrationVelocityFile, AFileWithoutTheNewKeysLoadsAndLeavesTheVelocityFamiliesAlone) {
  // Written before the velocity-based keys existed (the puma560 fixture of
  // test_calibration_file, unchanged since).
  const Calibration c = load_calibration(TAUGUARD_CAL_OLD_FIXTURE);
  EXPECT_FALSE(c.velocity_bins.has_value());
  for (const JointCalibration& j : c.joints) {
    EXPECT_FALSE(j.has("velocity"));
    EXPECT_FALSE(j.has("velocity_sensor"));
  }
  auto p = std::make_unique<det::Parameters<6>>(det::robots::puma560::kDefaults);
  apply_calibration(c, "puma560", *p);
  check_calibration_matches(c, *p);
  EXPECT_EQ(p->velocity_bins, det::robots::puma560::kDefaults.velocity_bins);
  EXPECT_EQ(p->velocity_bin_width, det::robots::puma560::kDefaults.velocity_bin_width);
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(p->velocity_gamma[j], det::robots::puma560::kDefaults.velocity_gamma[j]);
    EXPECT_EQ(p->velocity_table[j].upper[64], det::robots::puma560::kDefaults.velocity_table[j].upper[64]);
  }
}

const std::string kHead =
    "format: tauguard-calibration-1\nrobot: lwr4\ncontrol_period_s: 0.001\nobserver_gain: [20, 20]\n";

TEST(CalibrationVelocityFile, BadTablesNameTheField) {
  EXPECT_NE(error_of(kHead + "joints:\n  - joint: 1\n    velocity: {model_error: [1], lower: [0], upper: [2]}\n  - joint: 2\n")
                .find("joints[0].velocity: velocity tables need the file's velocity_bins"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "velocity_bins: {width_rad_s: 0.06, count: 3}\njoints:\n  - joint: 1\n"
                             "    velocity: {model_error: [1, 2], lower: [0, 0], upper: [2, 2]}\n  - joint: 2\n")
                .find("joints[0].velocity: 2 table entries for 3 velocity bins"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "velocity_bins: {width_rad_s: 0.06, count: 1}\njoints:\n  - joint: 1\n"
                             "    velocity: {model_error: [1]}\n  - joint: 2\n")
                .find("joints[0].velocity: missing field 'lower'"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "velocity_bins: {width_rad_s: 0.06, count: 1}\njoints:\n  - joint: 1\n"
                             "    velocity: {model_error: [1], lower: [3], upper: [2]}\n  - joint: 2\n")
                .find("joints[0].velocity.lower[0]: above upper"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "velocity_bins: {width_rad_s: 0.06, count: 4}\njoints:\n  - joint: 1\n  - joint: 2\n")
                .find(":5: velocity_bins.count: expected an odd whole number from 1 to 129, got 4"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "joints:\n  - joint: 1\n    velocity: {gamma: 1, tables: []}\n  - joint: 2\n")
                .find("joints[0].velocity.tables: unknown field"),
            std::string::npos);
}

TEST(CalibrationVelocityFile, AnotherBinLayoutThanTheDetectorsIsRefused) {
  Calibration c = load_calibration(TAUGUARD_CAL_VELOCITY_FIXTURE);
  auto p = std::make_unique<det::Parameters<7>>(det::robots::lwr4::kDefaults);
  apply_calibration(c, "lwr4", *p);
  p->velocity_bins = 129;  // changed after the calibration was applied
  try {
    check_calibration_matches(c, *p);
    FAIL() << "no error";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("velocity tables have 9 bins"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tauguard::calibration
