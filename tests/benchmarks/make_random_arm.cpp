// Writes a random serial revolute arm of N joints as the files of a robot outside the
// repository (docs/detector-file.md): its description (tauguard-robot-1, through the format's
// writer formats/robot/save_yaml), its model band (tauguard-model-band-1, through
// write_model_band), a detector file (tauguard-detector-1) with the constant thresholds on
// every joint. The arm is tests/support/random_arm's (random DH table, physically consistent
// inertia), drawn from the seed and N alone, so the same command writes the same files.
// For the scaling benchmark (toolchain/scaling.sh); the description and the detector file are
// read back by their readers.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "support/random_arm.hpp"
#include "tauguard/formats/detector/detector_file.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/formats/robot/model_band.hpp"
#include "tauguard/formats/robot/save_yaml.hpp"

namespace {

using namespace tauguard;

constexpr const char* kUsage = R"(usage: make_random_arm --dof N --out DIR [--seed S] [--name NAME]

Writes a random serial revolute arm of N joints (1 to 16) as a robot outside the repository:
  DIR/NAME.yaml               the description (tauguard-robot-1)
  DIR/NAME_model_band.yaml    its model band (tauguard-model-band-1; the bounds of
                              tests/robots/arm2, assumed)
  DIR/NAME_detector.yaml      its detector file (tauguard-detector-1): 1 kHz, torque
                              sensors, the constant thresholds on every joint
The DH table and the inertia are tests/support/random_arm's, drawn from (S, N) alone: the
same command writes the same files. The torque limits are set to twice a bound on the
arm's static gravity torque (at least 20 N m). Add the arm to a build with
-DTAUGUARD_EXTRA_ROBOTS=DIR/NAME_detector.yaml.

options:
  --dof N      joints, 1 to 16
  --out DIR    where to write (created)
  --seed S     seed (default 1), an unsigned integer
  --name NAME  the robot's name, a C++ identifier (default random<N>_s<S>)
  --help       this text

exit status: 0 success, 2 bad usage or a file that does not read back.
)";

int usage_error(const std::string& what) {
  std::cerr << "make_random_arm: " << what << "\nRun 'make_random_arm --help' for usage.\n";
  return 2;
}

unsigned long long whole(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  unsigned long long v = 0;
  try {
    v = std::stoull(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || text[0] == '-') {
    throw std::invalid_argument(option + ": not an unsigned integer: '" + text + "'");
  }
  return v;
}

// Twice a bound on joint i's static gravity torque: every link k >= i, its mass times g times
// the longest lever it can have about joint i's axis (the DH lengths between them plus its COM).
void set_torque_limits(robot::RobotDescription& r) {
  const int n = r.dof();
  std::vector<double> reach(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const auto& j = r.joints[static_cast<std::size_t>(k)];
    reach[static_cast<std::size_t>(k)] = j.pre.p.norm() + j.post.p.norm();
  }
  const double g = r.gravity.norm();
  for (int i = 0; i < n; ++i) {
    double lever = 0, torque = 0;
    for (int k = i; k < n; ++k) {
      if (k > i) lever += reach[static_cast<std::size_t>(k)];
      const auto& l = r.links[static_cast<std::size_t>(k)];
      torque += l.mass * g * (lever + reach[static_cast<std::size_t>(i)] + l.com.norm());
    }
    r.joints[static_cast<std::size_t>(i)].limits.torque = std::max(20.0, std::ceil(2 * torque));
  }
}

std::string list(int n, const std::string& value) {
  std::string s = "[";
  for (int j = 0; j < n; ++j) s += (j ? ", " : "") + value;
  return s + "]";
}

std::string joints_1_to(int n) {
  std::string s = "[";
  for (int j = 1; j <= n; ++j) s += (j > 1 ? ", " : "") + std::to_string(j);
  return s + "]";
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
}

int run(int dof, unsigned long long seed, const std::string& name, const std::string& dir) {
  std::filesystem::create_directories(dir);
  // One stream per (seed, N): the arm of N joints does not depend on which others are made.
  std::seed_seq seq{static_cast<unsigned>(seed), static_cast<unsigned>(seed >> 32), static_cast<unsigned>(dof)};
  std::mt19937_64 rng(seq);
  robot::RobotDescription arm = test::random_arm(dof, rng);
  arm.name = name;
  arm.file = dir + "/" + name + ".yaml";
  set_torque_limits(arm);
  robot::validate(arm);
  const std::string stem = dir + "/" + name;
  const std::string made = "made by make_random_arm --dof " + std::to_string(dof) + " --seed " + std::to_string(seed) +
                           " --name " + name + " (tests/benchmarks/make_random_arm.cpp)";
  robot::save_yaml(stem + ".yaml", arm,
                   {"A random serial revolute arm (tests/support/random_arm.cpp), " + made + ".",
                    "Torque limits: twice a bound on the static gravity torque."});
  const robot::RobotDescription back = robot::load_yaml(stem + ".yaml");
  if ((back.classical_parameters() - arm.classical_parameters()).cwiseAbs().maxCoeff() != 0 ||
      back.dof() != arm.dof()) {
    throw std::runtime_error(stem + ".yaml: does not read back as the arm written");
  }

  robot::ModelBand band;
  band.robot = name;
  band.source = "assumed, as for tests/robots/arm2 (the LWR's B_Q of thesis Table 3.1, 10 % parameter error)";
  const std::size_t pairs = static_cast<std::size_t>(dof * (dof - 1) / 2);
  band.qdd.assign(static_cast<std::size_t>(dof), 0.37725);
  band.qd_products.assign(pairs, 4.818e-5);
  band.qd_squares.assign(static_cast<std::size_t>(dof), 4.9527e-5);
  band.theta_is_relative = true;
  band.theta_relative = 0.10;
  {
    std::ofstream out(stem + "_model_band.yaml");
    robot::write_model_band(out, band, {"The model band of " + name + ", " + made + "."});
    if (!out) throw std::runtime_error(stem + "_model_band.yaml: cannot write");
  }

  std::string joints;
  for (int j = 1; j <= dof; ++j) {
    joints += "  - joint: " + std::to_string(j) +
              "\n    constant: {beta: 3.0}\n    constant_sensor: {beta: 1.5}\n    model_based: {constant: 0.5}\n";
  }
  write_text(stem + "_detector.yaml",
             "# The detector of " + name + ", " + made + ":\n# 1 kHz, torque sensors, the constant thresholds on every "
             "joint (assumed values).\nformat: tauguard-detector-1\nrobot: " + name + "\ndescription: " + name +
                 ".yaml\nmodel_band: " + name + "_model_band.yaml\nsources:\n  - \"" + made +
                 "\"\nsample_time_s: 0.001\nstate_estimate:\n  velocity_filter: {butterworth_order: 5, cutoff_hz: 20}\n"
                 "  acceleration_filter: {butterworth_order: 5, cutoff_hz: 20}\ntorque_sensors: true\nobserver_gain: " +
                 list(dof, "20") +
                 "\nmotor_friction: {from: description, coulomb_deadband_rad_s: 0.01}\nlink_friction: {coulomb: " +
                 list(dof, "0.1") +
                 ", coulomb_deadband_rad_s: 0.01}\nmodel_based_torque: sensor\ndecision: {combination: any}\n"
                 "monitors: {position_margin_rad: 0.035, torque_factor: 1.5, stale_cycles: 2}\nenabled:\n  constant: " +
                 joints_1_to(dof) + "\n  constant_sensor: " + joints_1_to(dof) + "\njoints:\n" + joints);
  detector_file::load_detector_file(stem + "_detector.yaml");

  std::cout << "wrote " << stem << "{.yaml,_model_band.yaml,_detector.yaml}: " << dof
            << " joints, " << arm.convention << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  long long dof = -1;
  unsigned long long seed = 1;
  std::string out, name;
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (a == "--help" || a == "-h") {
        std::cout << kUsage;
        return 0;
      }
      if (a != "--dof" && a != "--out" && a != "--seed" && a != "--name") return usage_error("unknown option '" + a + "'");
      if (i + 1 >= args.size()) return usage_error(a + " needs a value");
      const std::string& v = args[++i];
      if (a == "--dof") {
        const auto d = whole(a, v);
        if (d < 1 || d > 16) return usage_error("--dof: must be 1 to 16, got '" + v + "'");
        dof = static_cast<long long>(d);
      } else if (a == "--seed") {
        seed = whole(a, v);
      } else if (a == "--out") {
        out = v;
      } else {
        name = v;
      }
    }
  } catch (const std::invalid_argument& e) {
    return usage_error(e.what());
  }
  if (dof < 0) return usage_error("--dof is required");
  if (out.empty()) return usage_error("--out is required");
  if (name.empty()) name = "random" + std::to_string(dof) + "_s" + std::to_string(seed);
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_') || std::isdigit(static_cast<unsigned char>(name[0]))) {
      return usage_error("--name: must be a C++ identifier, got '" + name + "'");
    }
  }
  try {
    return run(static_cast<int>(dof), seed, name, out);
  } catch (const std::exception& e) {
    std::cerr << "make_random_arm: " << e.what() << "\n";
    return 2;
  }
}
