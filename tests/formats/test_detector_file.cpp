// formats/detector: the detector file (tauguard-detector-1, docs/detector-file.md). The
// shipped files load with the values their comments state; every bad input is refused with
// the file, the line, the field and the value, before anything is generated.
#include <gtest/gtest.h>

#include <string>

#include "support/robots.hpp"
#include "support/test_files.hpp"
#include "tauguard/formats/detector/detector_file.hpp"

namespace tauguard::detector_file {
namespace {

const std::string kSuite = "detector_file";

std::string error_of(const std::string& path) {
  try {
    load_detector_file(path);
  } catch (const DetectorFileError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong error type: ") + e.what();
  }
  return "no error";
}

// A file that starts from the shipped LWR file and changes what `extra` says.
std::string over_lwr(const std::string& name, const std::string& extra) {
  const std::string path = test::output_path(kSuite, name + "_detector.yaml");
  test::write_file(path, "format: tauguard-detector-1\nbase: " + test::source_path("robots/lwr4_detector.yaml") +
                             "\nrobot: " + name + "\n" + extra);
  return path;
}

// A file of its own (no base) for the puma560 description.
std::string standalone(const std::string& name, const std::string& body) {
  const std::string path = test::output_path(kSuite, name + "_detector.yaml");
  test::write_file(path, "format: tauguard-detector-1\nrobot: " + name + "\ndescription: " +
                             test::source_path("robots/puma560.yaml") + "\n" + body);
  return path;
}

TEST(DetectorFile, ShippedLwrFileHasItsStatedValues) {
  const DetectorFile d = load_detector_file(test::source_path("robots/lwr4_detector.yaml"));
  EXPECT_EQ(d.robot, "lwr4");
  EXPECT_EQ(d.dof, 7);
  EXPECT_EQ(d.sample_time_s, 0.001);
  EXPECT_EQ(d.velocity_filter.order, 5);
  EXPECT_EQ(d.velocity_filter.cutoff_hz, 20);
  EXPECT_TRUE(d.torque_sensors);
  EXPECT_TRUE(d.model_based_uses_sensor);
  ASSERT_TRUE(d.link_friction.has_value());
  EXPECT_EQ(d.link_friction->coulomb_plus[2], 0.9952);   // Table 2.3, joint 3
  EXPECT_EQ(d.link_friction->coulomb_minus[2], -0.9952);
  EXPECT_EQ(d.joints[1].families.at("time_variant").numbers.at("alpha"), 1.8727);  // Table 5.7
  EXPECT_EQ(d.enabled.at("time_variant"), (std::vector<bool>{true, true, true, false, false, false, false}));
  // Every file read is a dependency of the generated files.
  ASSERT_GE(d.inputs.size(), 3u);
  EXPECT_NE(d.inputs.back().find("lwr4_model_band.yaml"), std::string::npos);
}

TEST(DetectorFile, BaseGivesEverythingTheFileDoesNotReplace) {
  const DetectorFile shaft = load_detector_file(test::source_path("robots/puma560_shaft_detector.yaml"));
  const DetectorFile puma = load_detector_file(test::source_path("robots/puma560_detector.yaml"));
  EXPECT_EQ(shaft.robot, "puma560_shaft");
  EXPECT_NE(shaft.description, puma.description);
  EXPECT_EQ(shaft.observer_gain, puma.observer_gain);
  EXPECT_EQ(shaft.sample_time_s, puma.sample_time_s);
  // A field given again replaces the base's.
  const DetectorFile d = load_detector_file(over_lwr("lwr_fast", "sample_time_s: 0.0005\nobserver_gain: [30, 30, 30, 30, 30, 30, 30]\n"));
  EXPECT_EQ(d.sample_time_s, 0.0005);
  EXPECT_EQ(d.observer_gain[6], 30);
  EXPECT_EQ(d.velocity_filter.order, 5);  // from the base
}

TEST(DetectorFile, BadValuesNameFileLineFieldAndValue) {
  const std::string p1 = over_lwr("bad_gain", "observer_gain: [20, 20, -1, 20, 20, 20, 20]\n");
  EXPECT_EQ(error_of(p1), p1 + ":4: observer_gain[2]: K_I must be > 0, got -1");
  const std::string p2 = over_lwr("bad_count", "observer_gain: [20, 20, 20]\n");
  EXPECT_EQ(error_of(p2), p2 + ":4: observer_gain: has 3 values, the robot description has 7 joints");
  const std::string p3 = over_lwr("bad_type", "sample_time_s: fast\n");
  EXPECT_EQ(error_of(p3), p3 + ":4: sample_time_s: expected a finite number, got 'fast'");
  const std::string p4 = over_lwr("bad_key", "sampel_time_s: 0.001\n");
  EXPECT_NE(error_of(p4).find(p4 + ":4: sampel_time_s: unknown field 'sampel_time_s'"), std::string::npos) << error_of(p4);
  const std::string p5 = over_lwr("bad_order", "state_estimate:\n  velocity_filter: {butterworth_order: 12, cutoff_hz: 20}\n"
                                               "  acceleration_filter: {butterworth_order: 5, cutoff_hz: 20}\n");
  EXPECT_EQ(error_of(p5), p5 + ":5: state_estimate.velocity_filter.butterworth_order: expected 1 to 8, got 12");
  const std::string p6 = over_lwr("bad_friction", "link_friction: {coulomb_plus: [1, 1, 1, 1, 1, 1, 1], "
                                                  "coulomb_minus: [-1, -1, 0.5, -1, -1, -1, -1]}\n");
  EXPECT_EQ(error_of(p6), p6 + ":4: link_friction.coulomb_minus[2]: must be <= 0, got 0.5");
  const std::string p7 = over_lwr("bad_family", "enabled: {constant: [1], velocty: [2]}\n");
  EXPECT_NE(error_of(p7).find(p7 + ":4: enabled.velocty: unknown family 'velocty' (families: "), std::string::npos) << error_of(p7);
  const std::string p8 = over_lwr("bad_joint", "enabled: {constant: [1, 8]}\n");
  EXPECT_EQ(error_of(p8), p8 + ":4: enabled.constant[1]: joint 8 does not exist (1 to 7)");
  const std::string p9 = over_lwr("bad name", "");
  EXPECT_EQ(error_of(p9), p9 + ":3: robot: 'bad name' is not a C++ identifier (it names the generated namespace and files)");
  const std::string p10 = test::output_path(kSuite, "bad_format_detector.yaml");
  test::write_file(p10, "format: tauguard-detector-2\nrobot: x\n");
  EXPECT_EQ(error_of(p10), p10 + ":1: format: expected 'tauguard-detector-1', got 'tauguard-detector-2'");
}

TEST(DetectorFile, WhatTheDetectorNeedsIsChecked) {
  // Nyquist: 1 kHz has 500 Hz.
  const std::string p1 = over_lwr("above_nyquist", "state_estimate:\n  velocity_filter: {butterworth_order: 5, cutoff_hz: 600}\n"
                                                   "  acceleration_filter: {butterworth_order: 5, cutoff_hz: 20}\n");
  EXPECT_NE(error_of(p1).find("a cutoff of 600.000000 Hz is not below half the sample rate (500.000000 Hz)"), std::string::npos)
      << error_of(p1);
  // An enabled family needs its band widths on that joint: the velocity family's tables.
  const std::string p2 = over_lwr("no_tables", "enabled: {velocity: [2]}\n");
  EXPECT_NE(error_of(p2).find(p2 + ":4: enabled: enabled.velocity: joint 2: joints[1].velocity does not give its tables"), std::string::npos)
      << error_of(p2);
  // An r_s family needs the torque sensors.
  const std::string p3 = over_lwr("no_sensors", "torque_sensors: false\nenabled: {constant_sensor: [1]}\n");
  EXPECT_NE(error_of(p3).find("needs torque_sensors: true"), std::string::npos) << error_of(p3);
  // The binding calls model_band(): a file without a band is refused, not left to fail the build.
  const std::string p4 = standalone("no_band", "sample_time_s: 0.003\n");
  EXPECT_EQ(error_of(p4), p4 + ": model_band: missing (in this file and its bases)");
  // A named decision family must be enabled somewhere.
  const std::string p5 = over_lwr("named_off", "decision: {combination: named, family: velocity}\n");
  EXPECT_EQ(error_of(p5), p5 + ": decision.family: 'velocity' is not enabled on any joint");
}

TEST(DetectorFile, BrokenDescriptionAndBaseLoopsAreErrors) {
  const std::string robot = test::output_path(kSuite, "heavy_robot.yaml");
  std::string text = test::read_file(test::source_path("robots/puma560.yaml"));
  const auto at = text.find("mass:");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 5, "mass: -1 #");
  test::write_file(robot, text);
  const std::string p1 = test::output_path(kSuite, "negative_mass_detector.yaml");
  test::write_file(p1, "format: tauguard-detector-1\nrobot: negative_mass\ndescription: heavy_robot.yaml\n");
  const std::string e1 = error_of(p1);
  EXPECT_NE(e1.find(p1 + ":3: description: the robot description does not load: "), std::string::npos) << e1;
  EXPECT_NE(e1.find("mass"), std::string::npos) << e1;
  // A file that is its own base.
  const std::string p2 = test::output_path(kSuite, "loop_detector.yaml");
  test::write_file(p2, "format: tauguard-detector-1\nbase: loop_detector.yaml\n");
  EXPECT_NE(error_of(p2).find("base: bases nest more than 8 deep"), std::string::npos) << error_of(p2);
}

}  // namespace
}  // namespace tauguard::detector_file
