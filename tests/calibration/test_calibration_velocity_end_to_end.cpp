// The velocity-based chain on the LWR: a collision-free ch4-lwr-free run logged, replayed,
// fitted (eq. 4.45, 4.46 combined through eq. 4.21), the calibration applied in a replay
// and in the scene. The detector's own velocity bands must then cover every training cycle,
// be the fit's bands, and raise no false alarm on the training motion.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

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

std::string temp_path(const std::string& name) { return tauguard::test::output_path("calibration_velocity_end_to_end", name); }

sim::RunOptions quiet(double duration_s) { return tauguard::test::quiet_double_run(duration_s); }

TEST(CalibrationVelocityEndToEnd, FittedTablesCoverTheTrainingLogInTheDetectorsOwnBands) {
  constexpr double kSeconds = 7.0;  // several random quintic segments
  sim::RunOptions o = quiet(kSeconds);
  o.log_file = temp_path("train.csv");
  const sim::SceneSpec free = sim::load_scene(kRoot + "/host_sim/scenes/ch4-lwr-free.yaml");
  sim::run_scene(free, o);
  LogReadOptions ro;
  ro.robot = "lwr4";
  const Log log = read_log(o.log_file, ro);
  const Series train = replay(log, nullptr, {});
  ASSERT_TRUE(train.has_r_s);

  const RobotDefaults d = robot_defaults("lwr4");
  FitOptions fo;
  fo.joints = {0, 1};
  fo.velocity.min_bin_samples = 50;  // 7 s of motion: fewer cycles per bin than a real training set
  const FitResult f = fit({train}, d, fo);
  for (int j = 0; j < 2; ++j) {
    const VelocityJointFit& v = f.joints[static_cast<std::size_t>(j)].velocity;
    ASSERT_TRUE(v.fitted) << "joint " << j + 1;
    EXPECT_TRUE(v.combined);
    EXPECT_TRUE(v.motor.fitted && v.sensor.fitted);
    EXPECT_GE(v.bins_filled, 5) << "joint " << j + 1;  // the joint moved through several bins
    EXPECT_EQ(v.motor.gamma, v.sensor.gamma);         // gamma = gamma_s (eq. 4.47)
  }
  const Calibration cal = make_calibration(f, d, 0.001, d.observer_gain, fo.margin);
  const std::string cal_path = temp_path("ch4.yaml");
  save_calibration(cal_path, cal);

  // The log replayed with the file read back: the detector's velocity bands hold every
  // training cycle, with the peak at 1 / (1 + margin) of the half-width.
  const Calibration loaded = load_calibration(cal_path);
  const Series checked = replay(log, &loaded, {});
  const auto bands = check_bands(checked);
  for (int j = 0; j < 2; ++j) {
    for (Band b : {Band::kVelocity, Band::kVelocitySensor}) {
      const BandCheck& c = bands[static_cast<std::size_t>(j)][static_cast<std::size_t>(b)];
      EXPECT_EQ(c.cycles, log.rows());
      EXPECT_EQ(c.outside, 0) << "joint " << j + 1 << " " << band_name(b);
      EXPECT_NEAR(c.peak_ratio, 1 / 1.1, 1e-9) << "joint " << j + 1 << " " << band_name(b);
    }
    // The detector's band is the fit's: L, U of the cycle's bin about gamma h -+ the lag of
    // the table (eq. 4.35, 4.36, 4.38, 4.39), the lag summed here from the fit's own tables
    // and the replay's bins; a different bin lookup would show here.
    const VelocityJointFit& v = f.joints[static_cast<std::size_t>(j)].velocity;
    const double phi = checked.lag_phi[static_cast<std::size_t>(j)], w = checked.lag_input[static_cast<std::size_t>(j)];
    double lag_m = 0, lag_s = 0, prev_m = 0, prev_s = 0;
    for (int k = 0; k < checked.rows; ++k) {
      const auto b = static_cast<std::size_t>(checked.bin[static_cast<std::size_t>(k * checked.dof + j)]);
      const double xm = v.motor.model_error[b], xs = v.sensor.model_error[b];
      if (k > 0) {
        lag_m = phi * lag_m + w * (xm + prev_m);
        lag_s = phi * lag_s + w * (xs + prev_s);
      }
      prev_m = xm;
      prev_s = xs;
      const double h = checked.at(checked.h, k, j);
      const int vm = static_cast<int>(Band::kVelocity), vs = static_cast<int>(Band::kVelocitySensor);
      ASSERT_NEAR(checked.at(checked.lower[vm], k, j), v.motor.lower[b] + v.motor.gamma * h + lag_m, 1e-9) << k;
      ASSERT_NEAR(checked.at(checked.upper[vm], k, j), v.motor.upper[b] + v.motor.gamma * h + lag_m, 1e-9) << k;
      ASSERT_NEAR(checked.at(checked.lower[vs], k, j), v.sensor.lower[b] + v.sensor.gamma * h - lag_s, 1e-9) << k;
      ASSERT_NEAR(checked.at(checked.upper[vs], k, j), v.sensor.upper[b] + v.sensor.gamma * h - lag_s, 1e-9) << k;
    }
  }

  // The same motion as a scene with the calibration and the velocity families on joints 1
  // and 2: the training motion itself, so no false alarm (this checks the chain: file, scene
  // field, detector, fixed point within its 2 mN m; generalisation is --eval's job).
  sim::SceneSpec s = free;
  s.calibration_file = cal_path;
  s.families = {{"velocity", {1, 2}}, {"velocity_sensor", {1, 2}}};
  sim::RunOptions fixed = quiet(kSeconds);
  fixed.fixed_point = true;
  const sim::RunResult r = sim::run_scene(s, fixed);
  for (const char* name : {"velocity", "velocity_sensor"}) {
    bool seen = false;
    for (int c = 0; c < static_cast<int>(r.score.summary.size()); ++c) {
      if (std::string(sim::column_name(c)) != name) continue;
      seen = true;
      EXPECT_TRUE(r.score.summary[static_cast<std::size_t>(c)].enabled) << name;
      EXPECT_EQ(r.score.summary[static_cast<std::size_t>(c)].false_alarms, 0) << name;
    }
    EXPECT_TRUE(seen) << name;
  }
}

}  // namespace
}  // namespace tauguard::calibration
