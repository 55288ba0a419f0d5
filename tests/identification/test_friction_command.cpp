// tauguard-friction as a user runs it: host_sim's LWR swept at constant velocities on A1
// (a short form of Section 2.4.1's sweep), logged, and fitted from both torques of the log.
// The truth is the scene's: robots/lwr4.yaml's motor-side Coulomb levels (Table 2.2), the
// plant's link-side Coulomb level (Table 2.3) and the torque sensor's 0.1 N m bias:
//   commanded torque: C+- = motor C+- +- link Coulomb;  sensor: C+- = +- link Coulomb + bias.
#include <gtest/gtest.h>

#include "command_runner.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include <yaml-cpp/yaml.h>

#include "support/test_files.hpp"
#include "tauguard/host_sim/scene/run_scene.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"

namespace tauguard::identification {
namespace {

namespace fs = std::filesystem;

constexpr double kMotorCoulombPos = 0.2508, kMotorCoulombNeg = -0.2591;  // robots/lwr4.yaml, A1
constexpr double kLinkCoulomb = 0.9661;                                    // the scene's link_coulomb_Nm[0]
constexpr double kSensorBias = 0.1;

int run(const std::string& args, const std::string& out) { return test::run_command(TAUGUARD_FRICTION_EXE, args, out); }
std::string read(const std::string& path) { return test::read_text(path); }

// The sweep's log, written once for all tests.
const std::string& sweep_log() {
  static const std::string path = [] {
    const fs::path dir = fs::path(tauguard::test::output_dir("friction"));
    fs::create_directories(dir);
    const std::string log = (dir / "sweep.csv").string();
    sim::RunOptions o;
    o.progress = false;
    o.record_trace = false;
    o.log_file = log;
    sim::run_scene(sim::load_scene(std::string(TAUGUARD_SOURCE_DIR) + "/tests/identification/data/friction-sweep-short.yaml"), o);
    return log;
  }();
  return path;
}

YAML::Node fit(const std::string& torque) {
  const std::string out = sweep_log() + "." + torque + ".yaml", text = sweep_log() + "." + torque + ".txt";
  EXPECT_EQ(run("--robot lwr4 --joint 1 --torque " + torque + " --out " + out + " " + sweep_log(), text), 0) << read(text);
  const YAML::Node f = YAML::LoadFile(out);
  EXPECT_EQ(f["format"].as<std::string>(), "tauguard-friction-1");
  EXPECT_EQ(f["joints"][0]["joint"].as<int>(), 1);
  EXPECT_GE(f["joints"][0]["points"].as<int>(), 10);  // five speeds, both directions
  return f["joints"][0];
}

// One test for everything that needs the simulated sweep: each ctest case is its own
// process, and the sweep is most of its time.
TEST(FrictionCommand, SweepGivesBothTorquesFrictionAndNamesAJointNotSwept) {
  {  // commanded torque: the motor side and the link side
    const YAML::Node j = fit("commanded");
    EXPECT_NEAR(j["coulomb_pos"].as<double>(), kMotorCoulombPos + kLinkCoulomb, 0.05);
    EXPECT_NEAR(j["coulomb_neg"].as<double>(), kMotorCoulombNeg - kLinkCoulomb, 0.05);
    EXPECT_NEAR(j["viscous"].as<double>(), 0.0, 0.1);  // the scene has no viscous friction
  }
  {  // torque sensor: the link side and the sensor's bias
    const YAML::Node j = fit("sensor");
    const double cp = j["coulomb_pos"].as<double>(), cn = j["coulomb_neg"].as<double>();
    EXPECT_NEAR(cp, kLinkCoulomb + kSensorBias, 0.03);
    EXPECT_NEAR(cn, -kLinkCoulomb + kSensorBias, 0.03);
    // A constant sensor bias shifts both levels alike: it is their mean.
    EXPECT_NEAR(0.5 * (cp + cn), kSensorBias, 0.01);
    EXPECT_LT(j["standard_error"]["coulomb_pos"].as<double>(), 0.02);
  }
  // A joint that was not swept: a failure naming it.
  const std::string text = sweep_log() + ".j3.txt";
  EXPECT_EQ(run("--robot lwr4 --joint 3 " + sweep_log(), text), 1);
  EXPECT_NE(read(text).find("joint 3: 0 plateau(s) found"), std::string::npos) << read(text);
}

// The command line is checked before any log is read: no sweep needed.
TEST(FrictionCommand, BadCommandLinesAreRefusedWithTheirReason) {
  const fs::path dir = fs::path(tauguard::test::output_dir("friction_bad"));
  fs::create_directories(dir);
  const std::string text = (dir / "bad.txt").string(), log = (dir / "never-read.csv").string();
  EXPECT_EQ(run("--robot lwr4 " + log, text), 2);
  EXPECT_NE(read(text).find("--joint is required"), std::string::npos) << read(text);
  EXPECT_EQ(run("--robot lwr4 --joint 9 " + log, text), 2);
  EXPECT_NE(read(text).find("lwr4 has 7 joints"), std::string::npos) << read(text);
  EXPECT_EQ(run("--robot lwr4 --joint 1 --torque both " + log, text), 2);
  EXPECT_NE(read(text).find("--torque must be sensor or commanded"), std::string::npos) << read(text);
  EXPECT_EQ(run("--robot lwr4 --joint 1 /nonexistent/log.csv", text), 2);
  EXPECT_NE(read(text).find("/nonexistent/log.csv"), std::string::npos) << read(text);
  EXPECT_EQ(run("--help", text), 0);
  EXPECT_NE(read(text).find("Usage: tauguard-friction"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tauguard::identification
