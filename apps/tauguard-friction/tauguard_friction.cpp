// tauguard-friction: Coulomb (C+ and C- apart), viscous and optionally LuGre's static
// Stribeck curve of joints moved in constant-velocity sweeps (thesis Section 2.4.1, Tables
// 2.2 and 2.3), from tauguard-log-1 logs. The plateaus of each joint's velocity give one
// friction point each (identification/friction/friction_points.hpp); the fits are those of
// friction_fits.hpp. Prints a table per joint and optionally writes the points (CSV) and the
// fits (YAML).
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/identification/data/log_samples.hpp"
#include "tauguard/identification/friction/friction_fits.hpp"
#include "tauguard/identification/friction/friction_points.hpp"
#include "tauguard/formats/log/log_reader.hpp"
#include "tauguard/identification/model/robot_model.hpp"

namespace {

using namespace tauguard::identification;

constexpr const char* kUsage = R"(Usage: tauguard-friction --robot NAME --joint J [--joint J ...] [options] LOG.csv [LOG.csv ...]

Friction of joints moved alone at constant velocities (thesis Section 2.4.1: Table 2.2 from
the commanded motor torque, Table 2.3 from the joint torque sensors), from tauguard-log-1
logs (tauguard-sim --log, tauguard-fri-shim --log). Each plateau of a joint's velocity (a
run of at least --min-plateau-s whose velocity stays within --velocity-tolerance of its
first value, faster than --min-speed) gives one point: its mean velocity and the mean of
the joint's torque less the robot model's inverse dynamics. The points of each joint are
fitted with
  tau_f = C+ + Fv v  (v > 0),   tau_f = C- + Fv v  (v < 0)      (C- is negative)
by least squares with standard errors, and with --stribeck also with LuGre's static curve
  tau_ss(v) = sgn(v) (Fc + (Fs - Fc) exp(-(v/vs)^2)) + sigma2 v.

Options:
  --robot NAME            the robot of the logs (its generated model gives the dynamics)
  --joint J               a joint that was swept (1-based); repeat for several
  --torque sensor|commanded   which torque of the log (default sensor)
  --cutoff-hz F           zero-phase low-pass on q and the torques (default 10)
  --downsample K          keep every K-th prepared sample (default 1)
  --min-plateau-s S       shortest plateau (default 0.2)
  --velocity-tolerance F  relative velocity spread inside a plateau (default 0.03)
  --min-speed V           slower plateaus are ignored, rad/s (default 0.02)
  --stribeck              fit the Stribeck curve too (fails, with a message, without a dip)
  --points FILE.csv       write every point: joint, velocity, torque, samples
  --out FILE.yaml         write the fits (format tauguard-friction-1)
  --help                  this text
Exit status: 0 done, 1 a fit failed, 2 a bad command line or log.
)";

using tauguard::apps::UsageError;

struct Options {
  std::string robot, points_file, out_file;
  std::vector<int> joints;  // 1-based
  std::vector<std::string> logs;
  std::string torque = "sensor";
  SamplePreparation prep;
  PlateauDetection plateau;
  bool stribeck = false, help = false;
};

double number(const std::string& flag, const std::string& text, double min, double max) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !(v >= min && v <= max)) {
    throw UsageError(flag + ": '" + text + "' is not a number in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return v;
}

// --joint J: a 1-based joint number.
int joint_number(const std::string& text) {
  const double j = number("--joint", text, 1, 16);
  if (std::floor(j) != j) throw UsageError("--joint: not a whole number");
  return static_cast<int>(j);
}

// A number option in [min, max], into `to`.
template <class T>
void add_number(CLI::App& app, const std::string& option, T& to, double min, double max) {
  app.add_option_function<std::string>(option, [&to, option, min, max](const std::string& v) {
    to = static_cast<T>(number(option, v, min, max));
  });
}

Options parse(int argc, char** argv) {
  Options o;
  o.prep.downsample = 1;  // plateaus are averaged: keeping every sample costs nothing
  tauguard::apps::CommandLine cli("tauguard-friction");
  CLI::App& app = cli.app();
  app.add_option("logs", o.logs);
  app.add_option("--robot", o.robot);
  tauguard::apps::repeatable(app.add_option_function<std::vector<std::string>>("--joint", [&](const std::vector<std::string>& texts) {
    for (const std::string& text : texts) o.joints.push_back(joint_number(text));
  }));
  app.add_option_function<std::string>("--torque", [&](const std::string& v) {
    if (v != "sensor" && v != "commanded") throw UsageError("--torque must be sensor or commanded, got '" + v + "'");
    o.torque = v;
  });
  add_number(app, "--cutoff-hz", o.prep.cutoff_hz, 0.1, 1000);
  add_number(app, "--downsample", o.prep.downsample, 1, 1000);
  add_number(app, "--min-plateau-s", o.plateau.min_duration_s, 0.001, 1000);
  add_number(app, "--velocity-tolerance", o.plateau.velocity_tolerance, 1e-6, 1);
  add_number(app, "--min-speed", o.plateau.min_speed, 0, 100);
  app.add_flag("--stribeck", o.stribeck);
  app.add_option("--points", o.points_file);
  app.add_option("--out", o.out_file);
  o.help = !cli.parse(argc, argv);
  if (o.help) return o;
  if (o.robot.empty()) throw UsageError("--robot is required");
  if (o.joints.empty()) throw UsageError("--joint is required (the joint or joints that were swept)");
  if (o.logs.empty()) throw UsageError("no log given");
  o.prep.torque = o.torque == "sensor" ? TorqueSource::sensor : TorqueSource::commanded;
  return o;
}

struct JointResult {
  int joint = 0;  // 1-based
  std::vector<FrictionPoint> points;
  CoulombViscousFit cv;
  bool has_stribeck = false;
  StribeckFit stribeck;
  std::string stribeck_error;
};

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

void write_points(const std::string& path, const std::vector<JointResult>& results) {
  std::ofstream f(path);
  f << "joint,velocity_rad_s,friction_Nm,samples\n";
  for (const JointResult& r : results) {
    for (const FrictionPoint& p : r.points) f << r.joint << ',' << fmt(p.velocity) << ',' << fmt(p.torque) << ',' << p.samples << '\n';
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

void write_fits(const std::string& path, const Options& o, const std::vector<JointResult>& results) {
  std::ofstream f(path);
  f << "format: tauguard-friction-1\nrobot: " << o.robot << "\ntorque: " << o.torque << "\nsources: [";
  for (std::size_t i = 0; i < o.logs.size(); ++i) f << (i ? ", " : "") << '"' << o.logs[i] << '"';
  f << "]\njoints:\n";
  for (const JointResult& r : results) {
    f << "  - joint: " << r.joint << "\n    points: " << r.points.size() << "\n"
      << "    coulomb_pos: " << fmt(r.cv.coulomb_positive) << "\n    coulomb_neg: " << fmt(r.cv.coulomb_negative)
      << "\n    viscous: " << fmt(r.cv.viscous) << "\n    standard_error: {coulomb_pos: " << fmt(r.cv.se_coulomb_positive)
      << ", coulomb_neg: " << fmt(r.cv.se_coulomb_negative) << ", viscous: " << fmt(r.cv.se_viscous) << "}\n"
      << "    residual_rms: " << fmt(r.cv.residual_rms) << "\n";
    if (r.has_stribeck) {
      f << "    stribeck: {coulomb: " << fmt(r.stribeck.coulomb) << ", stiction: " << fmt(r.stribeck.stiction)
        << ", stribeck_velocity: " << fmt(r.stribeck.stribeck_velocity) << ", viscous: " << fmt(r.stribeck.viscous)
        << ", residual_rms: " << fmt(r.stribeck.residual_rms) << "}\n";
    }
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

int run(const Options& o) {
  const RobotModel& robot = robot_model(o.robot);
  for (int j : o.joints) {
    if (j > robot.dof) throw UsageError("--joint " + std::to_string(j) + ": " + o.robot + " has " + std::to_string(robot.dof) + " joints");
  }
  std::vector<JointResult> results;
  for (int j : o.joints) {
    JointResult r;
    r.joint = j;
    results.push_back(r);
  }
  tauguard::calibration::LogReadOptions read;
  read.robot = robot.name;
  for (const std::string& path : o.logs) {
    const auto log = tauguard::calibration::read_log(path, read);
    const Samples s = prepare_samples(log, robot, o.prep);
    for (JointResult& r : results) {
      const std::vector<FrictionPoint> p = sweep_friction_points(robot, s, r.joint - 1, o.plateau);
      r.points.insert(r.points.end(), p.begin(), p.end());
    }
  }
  int failures = 0;
  std::printf("%s: friction from %zu log(s), torque %s (tau_f = C+ + Fv v for v > 0, C- + Fv v for v < 0)\n",
              robot.name.c_str(), o.logs.size(), o.torque.c_str());
  std::printf("%5s %6s %10s %8s %10s %8s %12s %8s %8s\n", "joint", "points", "C+ (N m)", "+-se", "C- (N m)", "+-se",
              "Fv (Nms/rad)", "+-se", "rms");
  for (JointResult& r : results) {
    try {
      r.cv = fit_coulomb_viscous(r.points);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "tauguard-friction: joint %d: %zu plateau(s) found: %s\n", r.joint, r.points.size(), e.what());
      ++failures;
      continue;
    }
    std::printf("%5d %6zu %10.4f %8.4f %10.4f %8.4f %12.4f %8.4f %8.4f\n", r.joint, r.points.size(),
                r.cv.coulomb_positive, r.cv.se_coulomb_positive, r.cv.coulomb_negative, r.cv.se_coulomb_negative,
                r.cv.viscous, r.cv.se_viscous, r.cv.residual_rms);
    if (o.stribeck) {
      try {
        r.stribeck = fit_stribeck(r.points);
        r.has_stribeck = true;
        std::printf("      Stribeck: Fc %.4f, Fs %.4f N m, vs %.4f rad/s, sigma2 %.4f N m s/rad, rms %.4f\n",
                    r.stribeck.coulomb, r.stribeck.stiction, r.stribeck.stribeck_velocity, r.stribeck.viscous,
                    r.stribeck.residual_rms);
      } catch (const std::exception& e) {
        std::printf("      Stribeck: no fit (%s)\n", e.what());
      }
    }
  }
  if (!o.points_file.empty()) {
    write_points(o.points_file, results);
    std::printf("wrote %s\n", o.points_file.c_str());
  }
  if (!o.out_file.empty() && failures == 0) {
    write_fits(o.out_file, o, results);
    std::printf("wrote %s\n", o.out_file.c_str());
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parse(argc, argv);
    if (o.help) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    robot_model(o.robot);  // an unknown robot is a bad command line
  } catch (const UsageError& e) {
    std::fprintf(stderr, "tauguard-friction: %s\nRun 'tauguard-friction --help' for usage.\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "tauguard-friction: --robot: %s\n", e.what());
    return 2;
  }
  try {
    return run(o);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "tauguard-friction: %s\n", e.what());
    return 2;
  } catch (const tauguard::calibration::LogError& e) {
    std::fprintf(stderr, "tauguard-friction: %s\n", e.what());
    return 2;
  } catch (const DataError& e) {
    std::fprintf(stderr, "tauguard-friction: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-friction: %s\n", e.what());
    return 1;
  }
}
