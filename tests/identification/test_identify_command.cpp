// tauguard-identify as a user runs it: a simulated log written in the tauguard-log-1
// format, the parameter file it writes (values against the truth, bounds), and the errors
// for a clipped log and a bad option.
#include <gtest/gtest.h>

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

#include "log/log_writer.hpp"
#include "model/robot_model.hpp"

namespace tauguard::identification {
namespace {

namespace fs = std::filesystem;

// PUMA following sums of sines for `seconds` at 1 kHz, torque sensors = model + friction
// + noise; `clip_row` >= 0 puts joint 1 at its torque limit on that row.
void write_log(const std::string& path, double seconds, int clip_row) {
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
  std::vector<double> q(n), qd(n), qdd(n), tau(n), tau_s(n);
  for (int k = 0; k < static_cast<int>(seconds * 1000); ++k) {
    const double t = k * 1e-3;
    for (int j = 0; j < n; ++j) {
      const double mid = 0.5 * (robot.position_min[j] + robot.position_max[j]);
      const double amp = 0.12 * (robot.position_max[j] - robot.position_min[j]);
      q[j] = mid;
      qd[j] = qdd[j] = 0;
      for (int hh = 0; hh < 3; ++hh) {
        const double om = 2 * std::numbers::pi * (0.1 + 0.13 * hh + 0.03 * j);
        const double ph = 0.7 * hh + 1.3 * j;
        q[j] += amp / (hh + 1) * std::sin(om * t + ph);
        qd[j] += amp / (hh + 1) * om * std::cos(om * t + ph);
        qdd[j] -= amp / (hh + 1) * om * om * std::sin(om * t + ph);
      }
    }
    robot.inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    for (int j = 0; j < n; ++j) {
      tau[j] += (qd[j] > 0 ? robot.coulomb_positive[j] : robot.coulomb_negative[j]) + robot.viscous[j] * qd[j];
      tau_s[j] = tau[j] + g(rng);
    }
    if (k == clip_row) tau_s[0] = robot.torque_limit[0];
    w.row(t, q.data(), tau.data(), tau_s.data());
  }
  w.close();
}

int run(const std::string& args, const std::string& out) {
  const std::string cmd = std::string(TAUGUARD_IDENTIFY_EXE) + " " + args + " > " + out + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(IdentifyCommand, WritesTheParameterFileAndTheReport) {
  const fs::path dir = fs::temp_directory_path() / ("tauguard_identify_" + std::to_string(::getpid()));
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

  EXPECT_EQ(run("--robot puma560 --cutoff-hz x " + log, out), 2);
  EXPECT_NE(read(out).find("--cutoff-hz: 'x' is not a number"), std::string::npos) << read(out);
  EXPECT_EQ(run("--help", out), 0);
  EXPECT_NE(read(out).find("Usage: tauguard-identify"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tauguard::identification
