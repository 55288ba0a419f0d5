// The calibration file: YAML round trip, errors that name the file, line and field, the
// SHA-256 of its sources against the standard's test vectors, applying it to Parameters<N>,
// and the emitted header (generated at build time from data/puma560_calibration.yaml and
// compiled into this test) applying exactly the values the file applies.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "puma560/puma560_detector.hpp"
#include "tauguard/formats/calibration/calibration.hpp"
#include "tauguard/formats/calibration/calibration_apply.hpp"
#include "tauguard/formats/calibration/sha256.hpp"
#include "puma560_calibration.hpp"
#include "support/test_files.hpp"

namespace tauguard::calibration {
namespace {

namespace det = ::tauguard::detector;
namespace gen = ::tauguard::calibration::generated::puma560;

std::string temp_path(const std::string& name) { return tauguard::test::output_path("calibration_file", name); }

// Built by the compiler: the MCU build's way of taking a calibration.
constexpr det::Parameters<6> kCalibrated = gen::apply(det::robots::puma560::kDefaults);
static_assert(gen::fitted_for(det::robots::puma560::kDefaults));
static_assert(kCalibrated.tv_alpha[0] == 1.0000000000000002);

TEST(CalibrationFile, EmittedHeaderAppliesTheSameValuesAsTheFile) {
  const Calibration c = load_calibration(TAUGUARD_CAL_FIXTURE);
  auto p = std::make_unique<det::Parameters<6>>(det::robots::puma560::kDefaults);
  apply_calibration(c, "puma560", *p);
  check_calibration_matches(c, *p);
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(kCalibrated.constant_beta[j], p->constant_beta[j]) << j;
    EXPECT_EQ(kCalibrated.constant_sensor_beta[j], p->constant_sensor_beta[j]) << j;
    EXPECT_EQ(kCalibrated.tv_lwr_variant[j], p->tv_lwr_variant[j]) << j;
    EXPECT_EQ(kCalibrated.tv_alpha[j], p->tv_alpha[j]) << j;
    EXPECT_EQ(kCalibrated.tv_gamma[j], p->tv_gamma[j]) << j;
    EXPECT_EQ(kCalibrated.tv_eps_fr[j], p->tv_eps_fr[j]) << j;
    EXPECT_EQ(kCalibrated.tv_lwr_c[j], p->tv_lwr_c[j]) << j;
    EXPECT_EQ(kCalibrated.model_band_constant[j], p->model_band_constant[j]) << j;
  }
  // And the values are the file's, where it has them, and the defaults' where it does not.
  EXPECT_EQ(p->constant_beta[0], 4.333333333333333);
  EXPECT_EQ(p->tv_gamma[2], 3.0e-20);
  EXPECT_TRUE(p->tv_lwr_variant[2]);
  EXPECT_EQ(p->tv_gamma[1], det::robots::puma560::kDefaults.tv_gamma[1]);
  EXPECT_EQ(p->tv_eps_fr[1], det::robots::puma560::kDefaults.tv_eps_fr[1]);
  EXPECT_EQ(p->tv_alpha[1], 0.3653);
  EXPECT_EQ(p->constant_beta[4], det::robots::puma560::kDefaults.constant_beta[4]);
  EXPECT_EQ(p->model_band_constant[1], 0.70000000000000007);
  EXPECT_EQ(p->model_band_constant[0], det::robots::puma560::kDefaults.model_band_constant[0]);
}

TEST(CalibrationFile, YamlRoundTrip) {
  Calibration c;
  c.robot = "lwr4";
  c.control_period_s = 0.003;
  c.observer_gain = {20, 20, 25};
  c.margin = 0.15;
  c.sources = {{"a \"quoted\" name.csv", "ab12", 300}, {"b.csv", "cd34", 400}};
  c.evaluation = {{"held-out.csv", "ef56", 500}};
  c.notes = {"joint 3: never moved"};
  c.checks = {{"training", 1, "constant", 1 / 1.1, 0, 700}, {"evaluation", 3, "time_variant", 1.25, 7, 500},
              {"evaluation", 2, "constant", INFINITY, 500, 500}};
  c.joints.resize(3);
  c.joints[0].set_number("constant", "beta", 1.0 / 3);
  c.joints[0].set_number("constant_sensor", "beta", 2.0 / 3);
  c.joints[0].set_choice("time_variant", "variant", true);
  c.joints[0].set_number("time_variant", "alpha", 0.1);
  c.joints[0].set_number("time_variant", "gamma", -1e-5);
  c.joints[0].set_number("time_variant", "C", 0.5654);
  c.joints[1].set_choice("time_variant", "variant", false);
  c.joints[1].set_number("time_variant", "eps_fr", 1.98);
  c.joints[2].set_number("model_based", "constant", 0.1 + 0.2);
  const std::string path = temp_path("roundtrip.yaml");
  save_calibration(path, c);
  const Calibration r = load_calibration(path);
  EXPECT_EQ(r.robot, c.robot);
  EXPECT_EQ(r.control_period_s, c.control_period_s);
  EXPECT_EQ(r.observer_gain, c.observer_gain);
  EXPECT_EQ(r.margin, c.margin);
  ASSERT_EQ(r.sources.size(), 2u);
  EXPECT_EQ(r.sources[0].file, c.sources[0].file);
  EXPECT_EQ(r.sources[1].sha256, "cd34");
  EXPECT_EQ(r.sources[1].rows, 400);
  EXPECT_EQ(r.notes, c.notes);
  ASSERT_EQ(r.evaluation.size(), 1u);
  EXPECT_EQ(r.evaluation[0].file, "held-out.csv");
  EXPECT_EQ(r.evaluation[0].sha256, "ef56");
  EXPECT_EQ(r.evaluation[0].rows, 500);
  ASSERT_EQ(r.checks.size(), c.checks.size());
  for (std::size_t k = 0; k < c.checks.size(); ++k) {
    EXPECT_EQ(r.checks[k].logs, c.checks[k].logs) << k;
    EXPECT_EQ(r.checks[k].joint, c.checks[k].joint) << k;
    EXPECT_EQ(r.checks[k].family, c.checks[k].family) << k;
    EXPECT_EQ(r.checks[k].peak_over_band, c.checks[k].peak_over_band) << k;  // bit for bit, infinity too
    EXPECT_EQ(r.checks[k].cycles_outside, c.checks[k].cycles_outside) << k;
    EXPECT_EQ(r.checks[k].cycles, c.checks[k].cycles) << k;
  }
  ASSERT_EQ(r.joints.size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(r.joints[j].number("constant", "beta"), c.joints[j].number("constant", "beta")) << j;
    EXPECT_EQ(r.joints[j].number("constant_sensor", "beta"), c.joints[j].number("constant_sensor", "beta")) << j;
    EXPECT_EQ(r.joints[j].choice("time_variant", "variant"), c.joints[j].choice("time_variant", "variant")) << j;
    EXPECT_EQ(r.joints[j].number("time_variant", "alpha"), c.joints[j].number("time_variant", "alpha")) << j;
    EXPECT_EQ(r.joints[j].number("time_variant", "gamma"), c.joints[j].number("time_variant", "gamma")) << j;
    EXPECT_EQ(r.joints[j].number("time_variant", "eps_fr"), c.joints[j].number("time_variant", "eps_fr")) << j;
    EXPECT_EQ(r.joints[j].number("time_variant", "C"), c.joints[j].number("time_variant", "C")) << j;
    EXPECT_EQ(r.joints[j].number("model_based", "constant"), c.joints[j].number("model_based", "constant")) << j;
  }
}

std::string load_error(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  try {
    load_calibration(path);
  } catch (const CalibrationError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << " was accepted";
  return {};
}

TEST(CalibrationFile, BadFilesNameFileLineAndField) {
  const std::string head = "format: tauguard-calibration-1\nrobot: puma560\ncontrol_period_s: 0.001\nobserver_gain: [20]\n";
  std::string m = load_error("format.yaml", "format: tauguard-calibration-0\n");
  EXPECT_NE(m.find("format.yaml:1: format: expected 'tauguard-calibration-1'"), std::string::npos) << m;
  m = load_error("order.yaml", head + "joints:\n  - joint: 2\n");
  EXPECT_NE(m.find("order.yaml:6: joints[0].joint: expected 1"), std::string::npos) << m;
  m = load_error("field.yaml", head + "joints:\n  - joint: 1\n    time_variant: {alpha: 1, beta: 2}\n");
  EXPECT_NE(m.find("field.yaml:7: joints[0].time_variant.beta: unknown field"), std::string::npos) << m;
  m = load_error("number.yaml", head + "joints:\n  - joint: 1\n    constant: {beta: lots}\n");
  EXPECT_NE(m.find("number.yaml:7: joints[0].constant.beta: expected a finite number, got 'lots'"), std::string::npos) << m;
  m = load_error("band.yaml", head + "joints:\n  - joint: 1\n    model_based: {constant: -0.5}\n");
  EXPECT_NE(m.find("band.yaml:7: joints[0].model_based.constant: must be >= 0"), std::string::npos) << m;

  // The band checks: which logs, a joint of the file, a known family, counts that add up.
  const std::string tail = "joints:\n  - joint: 1\n";
  const std::string check = "checks:\n  - {logs: LOGS, joint: J, family: F, peak_over_band: 0.5, cycles_outside: O, cycles: 10}\n";
  const auto with = [&](const std::string& logs, const std::string& joint, const std::string& family, const std::string& out) {
    std::string c = check;
    c.replace(c.find("LOGS"), 4, logs);
    c.replace(c.find("J,"), 1, joint);
    c.replace(c.find("F,"), 1, family);
    c.replace(c.find("O,"), 1, out);
    return head + c + tail;
  };
  std::ofstream(temp_path("check_ok.yaml")) << with("evaluation", "1", "constant", "0");
  EXPECT_EQ(load_calibration(temp_path("check_ok.yaml")).checks.size(), 1u);
  m = load_error("check_logs.yaml", with("train", "1", "constant", "0"));
  EXPECT_NE(m.find("check_logs.yaml:6: checks[0].logs: expected training or evaluation, got 'train'"), std::string::npos) << m;
  m = load_error("check_joint.yaml", with("training", "2", "constant", "0"));
  EXPECT_NE(m.find("checks[0].joint: outside 1..1, got 2"), std::string::npos) << m;
  m = load_error("check_family.yaml", with("training", "1", "constnat", "0"));
  EXPECT_NE(m.find("checks[0].family: unknown family 'constnat'"), std::string::npos) << m;
  m = load_error("check_count.yaml", with("training", "1", "constant", "11"));
  EXPECT_NE(m.find("checks[0]: more cycles outside than cycles"), std::string::npos) << m;
}

TEST(CalibrationFile, ApplyRefusesAnotherRobotPeriodOrGain) {
  Calibration c = load_calibration(TAUGUARD_CAL_FIXTURE);
  auto p = std::make_unique<det::Parameters<6>>(det::robots::puma560::kDefaults);
  EXPECT_THROW(apply_calibration(c, "lwr4", *p), CalibrationError);
  p->sample_time = 0.003;
  EXPECT_THROW(check_calibration_matches(c, *p), CalibrationError);
  p->sample_time = 0.001;
  p->observer_gain[2] = 25;
  try {
    check_calibration_matches(c, *p);
    ADD_FAILURE() << "accepted K_I 25";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 3"), std::string::npos) << e.what();
  }
  c.joints.pop_back();
  EXPECT_THROW(apply_calibration(c, "puma560", *p), CalibrationError);
}

TEST(CalibrationFile, Sha256MatchesTheStandardsVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

}  // namespace
}  // namespace tauguard::calibration
