// tauguard-identify as a user runs it: a simulated log written in the tauguard-log-1
// format, the parameter file it writes (values against the truth, bounds), and the errors
// for a clipped log and a bad option.
#include <gtest/gtest.h>

#include "command_runner.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include "support/test_files.hpp"
#include "tauguard/formats/log/log_writer.hpp"
#include "tauguard/identification/model/robot_model.hpp"

namespace tauguard::identification {
namespace {

namespace fs = std::filesystem;

// PUMA following sums of sines for `seconds` at 1 kHz, torque sensors = model + friction
// + noise; `clip_row` >= 0 puts joint 1 at its torque limit on that row. With
// `damping_over_stiffness` > 0 the sensors read a flexible joint's spring instead (eq. 2.1:
// tau_J + D K^-1 d/dt tau_J = the model's torque, solved exactly for that torque linear
// within each millisecond).
void write_log(const std::string& path, double seconds, int clip_row, double t0 = 0, double damping_over_stiffness = 0) {
  const RobotModel& robot = robot_model("puma560");
  calibration::LogHeader h;
  h.robot = robot.name;
  h.control_period_s = 1e-3;
  h.dof = robot.dof;
  h.has_tau_s = true;
  calibration::LogWriter w(path, h);
  std::mt19937_64 rng(6);
  std::normal_distribution<double> g(0.0, 0.1);
  const int n = robot.dof;
  std::vector<double> q(n), qd(n), qdd(n), tau(n), tau_s(n), tau_J, previous;
  for (int k = 0; k < static_cast<int>(seconds * 1000); ++k) {
    const double t = k * 1e-3, tm = t0 + t;  // tm: the motion's time (t0 > 0: other motion)
    for (int j = 0; j < n; ++j) {
      const double mid = 0.5 * (robot.position_min[j] + robot.position_max[j]);
      const double amp = 0.12 * (robot.position_max[j] - robot.position_min[j]);
      q[j] = mid;
      qd[j] = qdd[j] = 0;
      for (int hh = 0; hh < 3; ++hh) {
        const double om = 2 * std::numbers::pi * (0.1 + 0.13 * hh + 0.03 * j);
        const double ph = 0.7 * hh + 1.3 * j;
        q[j] += amp / (hh + 1) * std::sin(om * tm + ph);
        qd[j] += amp / (hh + 1) * om * std::cos(om * tm + ph);
        qdd[j] -= amp / (hh + 1) * om * om * std::sin(om * tm + ph);
      }
    }
    robot.inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    for (int j = 0; j < n; ++j) {
      tau[j] += (qd[j] > 0 ? robot.coulomb_positive[j] : robot.coulomb_negative[j]) + robot.viscous[j] * qd[j];
    }
    if (damping_over_stiffness > 0) {
      // tau linear over the millisecond: the exact solution of c x' = tau - x.
      const double c = damping_over_stiffness;
      if (tau_J.empty()) tau_J = previous = tau;
      for (int j = 0; j < n; ++j) {
        const double slope = (tau[j] - previous[j]) / 1e-3;
        tau_J[j] = tau[j] - c * slope + (tau_J[j] - previous[j] + c * slope) * std::exp(-1e-3 / c);
      }
      previous = tau;
    }
    for (int j = 0; j < n; ++j) tau_s[j] = (damping_over_stiffness > 0 ? tau_J[j] : tau[j]) + g(rng);
    if (k == clip_row) tau_s[0] = robot.torque_limit[0];
    w.row(t, q.data(), tau.data(), tau_s.data());
  }
  w.close();
}

int run(const std::string& args, const std::string& out) { return test::run_command(TAUGUARD_IDENTIFY_EXE, args, out); }
std::string read(const std::string& path) { return test::read_text(path); }

TEST(IdentifyCommand, WritesTheParameterFileAndTheReport) {
  const fs::path dir = fs::path(tauguard::test::output_dir("identify"));
  fs::create_directories(dir);
  const std::string log = (dir / "puma.csv").string(), params = (dir / "params.yaml").string(),
                    out = (dir / "out.txt").string();
  write_log(log, 30.0, -1);
  ASSERT_EQ(run("--robot puma560 --t-threshold 5 --segment-s 10 --out " + params + " " + log, out), 0) << read(out);
  const std::string report = read(out);
  EXPECT_NE(report.find("3 segment(s) of 10 s"), std::string::npos) << report;
  EXPECT_NE(report.find("parameter | it1 estimate"), std::string::npos) << report;

  const YAML::Node y = YAML::LoadFile(params);
  EXPECT_EQ(y["format"].as<std::string>(), "tauguard-identification-1");
  EXPECT_EQ(y["robot"].as<std::string>(), "puma560");
  const RobotModel& robot = robot_model("puma560");
  ASSERT_EQ(y["base_parameters"].size(), static_cast<std::size_t>(robot.base_parameters));
  // Friction of joint 1 recovered to 0.5 % (the filtered, differentiated data carry a small
  // systematic error that the statistical bound does not cover); the bound 3 standard errors.
  const YAML::Node c1 = y["friction"][0]["coulomb_positive"];
  EXPECT_NEAR(c1["value"].as<double>(), robot.coulomb_positive[0], 0.005 * robot.coulomb_positive[0]);
  EXPECT_NEAR(c1["bound"].as<double>(), 3.0 * c1["standard_error"].as<double>(), 1e-12);
  // The torque's biggest parameter inside its bound and well determined.
  int inside = 0;
  for (int c = 0; c < robot.base_parameters; ++c) {
    const YAML::Node p = y["base_parameters"][c];
    EXPECT_EQ(p["name"].as<std::string>(), robot.base_names[c]);
    inside += std::abs(p["value"].as<double>() - robot.base_values[c]) <= p["bound"].as<double>() ? 1 : 0;
  }
  EXPECT_GE(inside, robot.base_parameters - 4);

  // A clipped torque: exit 2 and the file, line, column and value named.
  const std::string clipped = (dir / "clipped.csv").string();
  write_log(clipped, 3.0, 1200);
  EXPECT_EQ(run("--robot puma560 " + clipped, out), 2);
  const std::string err = read(out);
  EXPECT_NE(err.find("clipped.csv:"), std::string::npos) << err;
  EXPECT_NE(err.find("column tau_s1: value 97.6"), std::string::npos) << err;
  // Line of data row 1200: after the 4 header lines (format, robot, period, columns).
  EXPECT_NE(err.find(":1205:"), std::string::npos) << err;

  // Eq. 2.12's elasticity columns: the file gets D_j / K_j per joint; they need the
  // torque sensor.
  const std::string flexible = (dir / "flexible.csv").string();
  write_log(flexible, 30.0, -1, 0, 0.004);
  ASSERT_EQ(run("--robot puma560 --elasticity --min-speed 0.3 --no-elimination --out " + params + " " + flexible, out), 0)
      << read(out);
  const YAML::Node e = YAML::LoadFile(params)["elasticity"];
  ASSERT_TRUE(e.IsSequence());
  ASSERT_EQ(e.size(), 6u);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(e[j]["joint"].as<int>(), j + 1);
    EXPECT_NEAR(e[j]["damping_over_stiffness"]["value"].as<double>(), 0.004, 0.0004) << "joint " << j + 1;
  }
  EXPECT_FALSE(YAML::LoadFile(params)["friction"].IsNull());
  EXPECT_EQ(run("--robot puma560 --elasticity --torque commanded " + flexible, out), 2);
  EXPECT_NE(read(out).find("--elasticity needs --torque sensor"), std::string::npos) << read(out);

  EXPECT_EQ(run("--robot puma560 --cutoff-hz x " + log, out), 2);
  EXPECT_NE(read(out).find("--cutoff-hz: 'x' is not a number"), std::string::npos) << read(out);
  EXPECT_EQ(run("--help", out), 0);
  EXPECT_NE(read(out).find("Usage: tauguard-identify"), std::string::npos);
  fs::remove_all(dir);
}

int validate(const std::string& args, const std::string& out) {
  return test::run_command(TAUGUARD_VALIDATE_EXE, args, out);
}

// tauguard-identify-validate on the result: the table against the truth with its coverage
// count, and the held-out prediction error near the noise (0.1 N m) on the rows the fit
// uses; a wrong truth (another robot's sensor bias) shows as friction outside the bounds.
TEST(IdentifyCommand, ValidateComparesWithTheTruthAndPredictsHeldOutTorque) {
  const fs::path dir = fs::path(tauguard::test::output_dir("validate"));
  fs::create_directories(dir);
  const std::string log = (dir / "puma.csv").string(), heldout = (dir / "heldout.csv").string(),
                    params = (dir / "params.yaml").string(), out = (dir / "out.txt").string();
  write_log(log, 30.0, -1);
  write_log(heldout, 10.0, -1, 1000.0);
  ASSERT_EQ(run("--robot puma560 --t-threshold 5 --quiet --out " + params + " " + log, out), 0) << read(out);
  // This log's torque "sensor" carries the shipped friction (written so above).
  ASSERT_EQ(validate("--parameters " + params + " --friction-truth motor+link --heldout " + heldout, out), 0) << read(out);
  const std::string v = read(out);
  EXPECT_NE(v.find("base parameters (truth: the shipped model)"), std::string::npos) << v;
  EXPECT_NE(v.find("held-out " + heldout + ": "), std::string::npos) << v;
  // The friction of this log is the shipped one: inside the bounds for at least 15 of 18.
  const auto pos = v.find("friction (truth: the scene's)");
  ASSERT_NE(pos, std::string::npos) << v;
  const auto line = v.find("18 parameters", pos);
  ASSERT_NE(line, std::string::npos) << v;
  int kept = 0, within = 0;
  ASSERT_EQ(std::sscanf(v.c_str() + line, "18 parameters, %d kept; truth within the bound for %d of 18", &kept, &within), 2);
  EXPECT_GE(within, 15) << v.substr(pos);
  double rms = 0;
  const auto fit_rows = v.find("all joints", v.find("on the rows the fit uses"));
  ASSERT_EQ(std::sscanf(v.c_str() + fit_rows, "all joints %lf", &rms), 1) << v;
  EXPECT_LT(rms, 0.2);  // noise 0.1 N m, filtered
  EXPECT_GT(rms, 0.005);
  // The check can fail: a bias of 1 N m that the data do not have puts every Coulomb level out.
  ASSERT_EQ(validate("--parameters " + params + " --friction-truth motor+link --sensor-bias 1", out), 0);
  const std::string biased = read(out);
  const auto bl = biased.find("18 parameters", biased.find("friction (truth"));
  ASSERT_EQ(std::sscanf(biased.c_str() + bl, "18 parameters, %d kept; truth within the bound for %d of 18", &kept, &within), 2);
  EXPECT_LE(within, 6);
  EXPECT_EQ(validate("--parameters " + params + " --link-coulomb 1,2", out), 2);
  EXPECT_NE(read(out).find("--link-coulomb: 2 values, puma560 has 6 joints"), std::string::npos) << read(out);
  EXPECT_EQ(validate("--parameters " + log, out), 2);
  EXPECT_NE(read(out).find("not a tauguard-identification-1 file"), std::string::npos) << read(out);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tauguard::identification
