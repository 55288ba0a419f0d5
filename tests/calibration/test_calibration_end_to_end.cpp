// The chain from a simulated collision-free run to a calibrated scene: tauguard-sim's log
// of the detector's inputs, its replay through the firmware detector, the fits, the
// calibration file, and ch5-puma run with it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tauguard/formats/calibration/calibration_apply.hpp"
#include "tauguard/calibration/fit/fits/fit.hpp"
#include "tauguard/formats/log/log_reader.hpp"
#include "tauguard/calibration/fit/replay/replay.hpp"
#include "tauguard/host_sim/scene/run_scene.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"
#include "support/quiet_run.hpp"
#include "support/test_files.hpp"

namespace tauguard::calibration {
namespace {

const std::string kRoot = TAUGUARD_SOURCE_DIR;

std::string temp_path(const std::string& name) { return tauguard::test::output_path("calibration_end_to_end", name); }

sim::RunOptions quiet(double duration_s) { return tauguard::test::quiet_double_run(duration_s); }

// A collision-free run of ch5-puma-free logged and replayed.
struct Logged {
  Log log;
  Series series;
};
Logged log_run(const std::string& scene, double duration_s, const std::string& name) {
  sim::RunOptions o = quiet(duration_s);
  o.log_file = temp_path(name);
  sim::run_scene(sim::load_scene(kRoot + "/host_sim/scenes/" + scene), o);
  LogReadOptions ro;
  ro.robot = "puma560";
  Logged l{read_log(o.log_file, ro), {}};
  l.series = replay(l.log, nullptr, {});
  return l;
}

TEST(CalibrationEndToEnd, LogHoldsWhatTheDetectorReceived) {
  // The run's own trace (every cycle) against the replay of its log: the same residuals,
  // so the log holds what the detector's Input received.
  sim::RunOptions o = quiet(0.5);
  o.record_trace = true;
  o.trace_points = 1000;
  o.log_file = temp_path("short.csv");
  const sim::RunResult run = sim::run_scene(sim::load_scene(kRoot + "/host_sim/scenes/ch5-puma-free.yaml"), o);
  const Log log = read_log(o.log_file);
  EXPECT_EQ(log.header.robot, "puma560");
  EXPECT_EQ(log.header.control_period_s, 0.001);
  EXPECT_EQ(log.header.meta("observer_gain"), "20,20,20,20,20,20");
  ASSERT_EQ(log.rows(), 500);
  // The plant's torque sensor reading goes to the Input (and so to the log) even where the
  // robot's detector has no torque sensors and ignores it, as for the PUMA.
  EXPECT_TRUE(log.header.has_tau_s);
  // The start pose of the trajectory (joint 2 at 90 deg, joint 3 at -90 deg), as encoded.
  EXPECT_NEAR(log.q_at(0, 1), M_PI / 2, 1e-5);
  EXPECT_NEAR(log.q_at(0, 2), -M_PI / 2, 1e-5);
  const Series s = replay(log, nullptr, {});
  EXPECT_FALSE(s.has_r_s);
  ASSERT_EQ(run.trace.samples().size(), 500u);
  double peak = 0, worst = 0;
  for (int k = 0; k < 500; ++k) {
    const auto& x = run.trace.samples()[static_cast<std::size_t>(k)];
    EXPECT_EQ(x.t, log.t[static_cast<std::size_t>(k)]);
    for (int j = 0; j < 6; ++j) {
      peak = std::max(peak, std::fabs(s.at(s.r, k, j)));
      worst = std::max(worst, std::fabs(static_cast<double>(x.r[static_cast<std::size_t>(j)]) - s.at(s.r, k, j)));
    }
  }
  EXPECT_GT(peak, 0.1);         // the residual is not trivially zero ...
  EXPECT_LT(worst, 1e-6 * peak + 1e-9);  // ... and the replay's equals the run's (traced as float)
}

TEST(CalibrationEndToEnd, CalibratedBandsCoverTrainingAndCh5RaisesNoFalseAlarm) {
  // One pass of the Table 5.1 motion (5 s), fitted on joints 1-3 as the thesis did.
  const Logged train = log_run("ch5-puma-free.yaml", 5.0, "train.csv");
  const RobotDefaults d = robot_defaults("puma560");
  FitOptions fo;
  fo.joints = {0, 1, 2};
  const FitResult f = fit({train.series}, d, fo);
  // 5 s leave most velocity bins short of samples: the velocity-based fit says so (one
  // warning per joint, test_calibration_velocity_fit checks them); nothing else may warn.
  for (const std::string& w : f.warnings) EXPECT_NE(w.find(": velocity tables: "), std::string::npos) << w;
  const Calibration cal = make_calibration(f, d, 0.001, d.observer_gain, fo.margin);
  const std::string cal_path = temp_path("ch5.yaml");
  save_calibration(cal_path, cal);

  // The replay with the calibration applied, through the detector's own bands: every
  // training cycle inside, the peak at 1 / (1 + margin) of the half-width.
  const Series checked = replay(train.log, &cal, {});
  const auto bands = check_bands(checked);
  for (int j = 0; j < 3; ++j) {
    for (Band b : {Band::kConstant, Band::kTimeVariant}) {
      const BandCheck& c = bands[static_cast<std::size_t>(j)][static_cast<std::size_t>(b)];
      EXPECT_EQ(c.outside, 0) << "joint " << j + 1 << " " << band_name(b);
      EXPECT_NEAR(c.peak_ratio, 1 / 1.1, 1e-9) << "joint " << j + 1 << " " << band_name(b);
    }
    // The band the detector computed is the fit's: centre gamma h + eps_fr lag(tau_fr).
    const JointFit& jf = f.joints[static_cast<std::size_t>(j)];
    for (int k = 0; k < checked.rows; k += 97) {
      const double centre = jf.gamma * checked.at(checked.h, k, j) + jf.theta * checked.at(checked.friction_lag, k, j);
      const int tv = static_cast<int>(Band::kTimeVariant);
      EXPECT_NEAR(checked.at(checked.upper[tv], k, j), centre + jf.alpha, 1e-9);
      EXPECT_NEAR(checked.at(checked.lower[tv], k, j), centre - jf.alpha, 1e-9);
    }
  }

  // ch5-puma's first 5 s (collisions 1 and 2) with the calibration: scored against truth.
  sim::SceneSpec s = sim::load_scene(kRoot + "/host_sim/scenes/ch5-puma.yaml");
  s.calibration_file = cal_path;
  const sim::RunResult r = sim::run_scene(s, quiet(5.0));
  // Measured (2026-12-15): both bands detect both impulses, without a false alarm. The
  // collision-free part of this run is the training motion itself, so this checks the chain
  // (file, scene field, detector), not generalisation: tauguard-calibrate --eval does that.
  ASSERT_EQ(r.score.events.size(), 2u);
  for (int c : {0, 5}) {  // constant, time_variant
    const sim::ColumnSummary& cs = r.score.summary[static_cast<std::size_t>(c)];
    EXPECT_TRUE(cs.enabled) << sim::column_name(c);
    EXPECT_EQ(cs.false_alarms, 0) << sim::column_name(c);
    EXPECT_GE(cs.detected, 1) << sim::column_name(c);
  }
  // A calibration for another control period is refused by the scene.
  Calibration other = cal;
  other.control_period_s = 0.003;
  save_calibration(temp_path("other.yaml"), other);
  s.calibration_file = temp_path("other.yaml");
  EXPECT_THROW(sim::run_scene(s, quiet(0.1)), sim::SceneError);
}

}  // namespace
}  // namespace tauguard::calibration
