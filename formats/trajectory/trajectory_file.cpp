#include "tauguard/formats/trajectory/trajectory_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <vector>

#include "tauguard/formats/trajectory/fourier.hpp"
#include "tauguard/formats/trajectory/random_quintic.hpp"
#include "tauguard/formats/trajectory/sweep.hpp"
#include "tauguard/formats/common/text.hpp"
#include "tauguard/formats/common/yaml_field.hpp"
#include "tauguard/formats/trajectory/via_points.hpp"

namespace tauguard::sim {

namespace {

constexpr const char* kFormat = "tauguard-trajectory-1";
constexpr double kDeg = std::numbers::pi / 180.0;

using formats::Field;

// A quantity given in degrees (`<base>_deg`) or radians (`<base>_rad`), exactly one of the
// two; the factor converts the chosen one to radians.
std::pair<Field, double> angle(const Field& s, const std::string& base) {
  const std::string key = s.one_of(base + "_deg", base + "_rad");
  return {s[key], key.ends_with("_deg") ? kDeg : 1.0};
}

Vec joint_vector(const Field& n, double factor, int dof) {
  const std::vector<double> v = n.numbers();
  if (static_cast<int>(v.size()) != dof)
    n.fail("has " + std::to_string(v.size()) + " values, the robot has " + std::to_string(dof) + " joints");
  Vec out(dof);
  for (int j = 0; j < dof; ++j) out[j] = v[static_cast<std::size_t>(j)] * factor;
  return out;
}

// A 1-based joint number in the file, 0-based index out.
int joint_index(const Field& n, int dof) {
  const long j = n.integer();
  if (j < 1 || j > dof)
    n.fail("joint " + std::to_string(j) + " does not exist (the robot's joints are 1.." + std::to_string(dof) + ")");
  return static_cast<int>(j - 1);
}

std::unique_ptr<Trajectory> via_points(const Field& s, int dof) {
  s.only_keys({"t_s", "q_deg", "q_rad"});
  const Field t_node = s["t_s"];
  const std::vector<double> t = t_node.numbers();
  if (t.empty()) t_node.fail("no via points");
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (k == 0 && t[0] < 0) t_node.at(0).fail("time " + format_number(t[0]) + " s is negative");
    if (k > 0 && !(t[k] > t[k - 1]))
      t_node.at(k).fail("time " + format_number(t[k]) + " s is not after the previous time " +
                        format_number(t[k - 1]) + " s (times must increase strictly)");
  }
  const auto [q_node, factor] = angle(s, "q");
  if (static_cast<int>(q_node.size()) != dof)
    q_node.fail("has " + std::to_string(q_node.size()) + " joint rows, the robot has " + std::to_string(dof) +
                " joints (one row per joint, each with one angle per time)");
  std::vector<Vec> points(t.size(), Vec::Zero(dof));
  for (int j = 0; j < dof; ++j) {
    const Field row = q_node.at(static_cast<std::size_t>(j));
    const std::vector<double> q = row.numbers();
    if (q.size() != t.size())
      row.fail("joint " + std::to_string(j + 1) + " has " + std::to_string(q.size()) + " angles, t_s has " +
               std::to_string(t.size()) + " times");
    for (std::size_t k = 0; k < t.size(); ++k) points[k][j] = q[k] * factor;
  }
  return std::make_unique<ViaPointTrajectory>(t, std::move(points));
}

std::unique_ptr<Trajectory> random_quintic(const Field& s, const robot::RobotDescription& robot) {
  s.only_keys({"seed", "duration_s", "joints", "start_deg", "start_rad", "margin_deg", "margin_rad",
               "speed_fraction", "min_segment_s"});
  const int dof = robot.dof();
  RandomQuinticOptions o;
  const long seed = s["seed"].integer();
  if (seed < 0) s["seed"].fail("seed " + std::to_string(seed) + " is negative");
  o.seed = static_cast<std::uint64_t>(seed);
  o.duration = s["duration_s"].number();
  if (!(o.duration > 0)) s["duration_s"].fail("duration " + format_number(o.duration) + " s must be positive");
  const Field joints = s["joints"];
  for (std::size_t k = 0, n = joints.size(); k < n; ++k) {
    const int j = joint_index(joints.at(k), dof);
    if (std::count(o.moving_joints.begin(), o.moving_joints.end(), j))
      joints.at(k).fail("joint " + std::to_string(j + 1) + " is listed twice");
    o.moving_joints.push_back(j);
  }
  if (o.moving_joints.empty()) joints.fail("no joints to move");
  if (s.has("start_deg") || s.has("start_rad")) {
    const auto [n, f] = angle(s, "start");
    o.start = joint_vector(n, f, dof);
  }
  const auto [margin, mf] = angle(s, "margin");
  o.margin = margin.number() * mf;
  if (o.margin < 0) margin.fail("margin " + format_number(margin.number()) + " is negative");
  o.speed_fraction = s["speed_fraction"].number();
  if (!(o.speed_fraction > 0 && o.speed_fraction <= 1))
    s["speed_fraction"].fail("speed fraction " + format_number(o.speed_fraction) + " is not in (0, 1]");
  if (s.has("min_segment_s")) o.min_segment = s["min_segment_s"].number();
  try {
    return std::make_unique<RandomQuinticTrajectory>(joint_limits(robot), o);
  } catch (const std::invalid_argument& e) {
    s.fail(e.what());  // e.g. a margin that leaves no range of one joint of this robot
  }
}

std::unique_ptr<Trajectory> sweep(const Field& s, int dof) {
  s.only_keys({"joint", "from_deg", "from_rad", "to_deg", "to_rad", "speeds_rad_s", "speed_range_rad_s",
               "acceleration_rad_s2", "dwell_s", "hold_deg", "hold_rad"});
  SweepOptions o;
  o.joint = joint_index(s["joint"], dof);
  const auto [from, ff] = angle(s, "from");
  const auto [to, tf] = angle(s, "to");
  o.from = from.number() * ff;
  o.to = to.number() * tf;
  if (o.from == o.to) to.fail("the sweep goes nowhere: from and to are both " + format_number(to.number()));
  const bool list = s.has("speeds_rad_s"), range = s.has("speed_range_rad_s");
  if (list == range) s.fail("give exactly one of 'speeds_rad_s' (a list) or 'speed_range_rad_s' {first, step, last}");
  if (list) {
    const Field sp = s["speeds_rad_s"];
    o.speeds = sp.numbers();
    if (o.speeds.empty()) sp.fail("no speeds");
    for (std::size_t k = 0; k < o.speeds.size(); ++k)
      if (!(o.speeds[k] > 0)) sp.at(k).fail("speed " + format_number(o.speeds[k]) + " rad/s must be positive");
  } else {
    const Field r = s["speed_range_rad_s"];
    r.only_keys({"first", "step", "last"});
    try {
      o.speeds = sweep_speeds(r["first"].number(), r["step"].number(), r["last"].number());
    } catch (const std::invalid_argument& e) {
      r.fail(e.what());
    }
  }
  o.acceleration = s["acceleration_rad_s2"].number();
  if (!(o.acceleration > 0))
    s["acceleration_rad_s2"].fail("acceleration " + format_number(o.acceleration) + " rad/s^2 must be positive");
  o.dwell = s.has("dwell_s") ? s["dwell_s"].number() : 0.0;
  if (o.dwell < 0) s["dwell_s"].fail("dwell " + format_number(o.dwell) + " s is negative");
  o.hold = Vec::Zero(dof);
  if (s.has("hold_deg") || s.has("hold_rad")) {
    const auto [n, f] = angle(s, "hold");
    o.hold = joint_vector(n, f, dof);
  }
  try {
    return std::make_unique<SweepTrajectory>(o);
  } catch (const std::invalid_argument& e) {
    s.fail(e.what());  // e.g. a speed that cannot be reached within the range
  }
}

// a and b: one row per joint, the same number of harmonics in each, rad/s.
std::vector<std::vector<double>> coefficient_rows(const Field& n, int dof) {
  if (static_cast<int>(n.size()) != dof)
    n.fail("has " + std::to_string(n.size()) + " joint rows, the robot has " + std::to_string(dof) + " joints");
  std::vector<std::vector<double>> rows;
  for (int j = 0; j < dof; ++j) {
    const Field row = n.at(static_cast<std::size_t>(j));
    rows.push_back(row.numbers());
    if (rows.back().empty()) row.fail("no harmonics");
    if (rows.back().size() != rows.front().size())
      row.fail("joint " + std::to_string(j + 1) + " has " + std::to_string(rows.back().size()) +
               " harmonics, joint 1 has " + std::to_string(rows.front().size()));
  }
  return rows;
}

std::unique_ptr<Trajectory> fourier(const Field& s, int dof) {
  s.only_keys({"base_frequency_hz", "periods", "q0_deg", "q0_rad", "a", "b"});
  FourierOptions o;
  o.base_frequency_hz = s["base_frequency_hz"].number();
  if (!(o.base_frequency_hz > 0))
    s["base_frequency_hz"].fail("frequency " + format_number(o.base_frequency_hz) + " Hz must be positive");
  const long periods = s["periods"].integer();
  if (periods < 1 || periods > 100000) s["periods"].fail("periods " + std::to_string(periods) + " is not in 1..100000");
  o.periods = static_cast<int>(periods);
  const auto [q0, f] = angle(s, "q0");
  o.q0 = joint_vector(q0, f, dof);
  o.a = coefficient_rows(s["a"], dof);
  o.b = coefficient_rows(s["b"], dof);
  if (o.b[0].size() != o.a[0].size())
    s["b"].fail("has " + std::to_string(o.b[0].size()) + " harmonics per joint, a has " + std::to_string(o.a[0].size()));
  try {
    return std::make_unique<FourierTrajectory>(std::move(o));
  } catch (const std::invalid_argument& e) {
    s.fail(e.what());  // e.g. coefficients that do not start at rest
  }
}

}  // namespace

std::unique_ptr<Trajectory> load_trajectory_string(const std::string& text, const std::string& name_for_errors,
                                                   const robot::RobotDescription& robot) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw TrajectoryFileError(name_for_errors + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  const Field root(doc, "", &name_for_errors, formats::raise_as<TrajectoryFileError>);
  if (!doc.IsMap()) root.fail("expected a mapping with 'format: " + std::string(kFormat) + "'");
  root.only_keys({"format", "robot", "description", "kind", "via_points", "random_quintic", "sweep", "fourier"});
  const std::string format = root["format"].text();
  if (format != kFormat) root["format"].fail("unknown format '" + format + "' (expected '" + kFormat + "')");
  if (root.has("robot") && root["robot"].text() != robot.name)
    root["robot"].fail("the file is for robot '" + root["robot"].text() + "', it was loaded for '" + robot.name + "'");
  const Field kind = root["kind"];
  const std::string k = kind.text();
  for (const char* other : {"via_points", "random_quintic", "sweep", "fourier"})
    if (other != k && root.has(other))
      root[other].fail("section '" + std::string(other) + "' given but kind is '" + k + "'");
  if (k == "via_points") return via_points(root["via_points"], robot.dof());
  if (k == "random_quintic") return random_quintic(root["random_quintic"], robot);
  if (k == "sweep") return sweep(root["sweep"], robot.dof());
  if (k == "fourier") return fourier(root["fourier"], robot.dof());
  kind.fail("unknown kind '" + k + "' (valid: via_points, random_quintic, sweep, fourier)");
}

std::unique_ptr<Trajectory> load_trajectory(const std::string& path, const robot::RobotDescription& robot) {
  std::ifstream in(path);
  if (!in) throw TrajectoryFileError(path + ": cannot open the trajectory file");
  std::stringstream text;
  text << in.rdbuf();
  return load_trajectory_string(text.str(), path, robot);
}

std::string random_quintic_file(const std::string& robot_name, int dof, const RandomQuinticOptions& o,
                                const std::string& comment) {
  std::ostringstream y;
  y.precision(17);
  y << "# " << comment << "\n";
  y << "format: tauguard-trajectory-1\nkind: random_quintic\nrobot: " << robot_name << "\n";
  y << "random_quintic:\n  seed: " << o.seed << "\n  duration_s: " << o.duration << "\n  joints: [";
  for (std::size_t i = 0; i < o.moving_joints.size(); ++i) y << (i ? ", " : "") << o.moving_joints[i] + 1;
  y << "]\n  start_rad: [";
  for (int j = 0; j < dof; ++j) y << (j ? ", " : "") << o.start[j];
  y << "]\n  margin_rad: " << o.margin << "\n  speed_fraction: " << o.speed_fraction << "\n";
  return y.str();
}

std::string fourier_file(const std::string& robot_name, int dof, const FourierOptions& o, const std::string& comment) {
  std::ostringstream y;
  y.precision(17);
  y << "# " << comment << "\n";
  y << "format: tauguard-trajectory-1\nkind: fourier\nrobot: " << robot_name << "\n";
  y << "fourier:\n  base_frequency_hz: " << o.base_frequency_hz << "\n  periods: " << o.periods << "\n  q0_rad: [";
  for (int j = 0; j < dof; ++j) y << (j ? ", " : "") << o.q0[j];
  y << "]\n";
  const auto rows = [&](const char* name, const std::vector<std::vector<double>>& m) {
    y << "  " << name << ":\n";
    for (const auto& row : m) {
      y << "    - [";
      for (std::size_t l = 0; l < row.size(); ++l) y << (l ? ", " : "") << row[l];
      y << "]\n";
    }
  };
  rows("a", o.a);
  rows("b", o.b);
  return y.str();
}

}  // namespace tauguard::sim
