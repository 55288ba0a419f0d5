#include "tauguard/apps/tauguard-em/em_options.hpp"

#include "tauguard/apps/common/command_line.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace tauguard::calibration {

const char* const kEmUsage = R"(usage: tauguard-em --robot FILE --trajectory FILE [options]

Prints the trajectory estimation metric EM[q] of the thesis's eq. 3.28 and 3.32: the time
integral of w_t(t) sum_j w_j (sum_k |Y_kj(q) theta_hat| B_Q[k] + sum_p |Y_jp(q,qd,qdd)| B_Theta[p])
on the reference trajectory (q, qd, qdd from the trajectory file itself), split into its
B_Q term (velocity and acceleration estimation errors) and its B_Theta term (base parameter
errors). Smaller is better: a trajectory with a smaller EM lets a model-based threshold be
tighter. Units: N m s.

options:
  --robot FILE             robot description: tauguard YAML (tauguard-robot-1) or URDF (.urdf)
  --urdf-overrides FILE    for URDF input: acceleration limits, friction, rotor inertia
  --trajectory FILE        trajectory, format tauguard-trajectory-1 (host_sim/trajectories/)
  --model-band FILE        B_Q and B_Theta, format tauguard-model-band-1 (default for
                           robots/X.yaml: robots/X_model_band.yaml)
  --joint-weights W1,...   one weight w_j >= 0 per joint of the robot (default: all 1)
  --joints J1,J2,...       only these joints (1-based) contribute; the others get weight 0
  --held-joints J1,...     joints whose velocity and acceleration are known exactly (held
                           still): B_Q of every Q component with their qdd or qd set to 0
  --time-weight T0:T1:W    weight W >= 0 on [T0, T1) s (repeatable, no overlaps; 1 elsewhere)
  --step S                 longest integration step in s (default 0.001)
  --per-joint              also print every joint's share
  --help                   this text

Integration: the composite trapezoid rule over [0, duration] of the trajectory, cut at the
ends of every --time-weight interval, each piece in equal steps no longer than S.

exit status: 0 success, 2 bad input (options, files), 1 a run-time failure.
)";

namespace {

double parse_number(const std::string& option, const std::string& text, const std::string& item) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(item.c_str(), &end);
  if (item.empty() || end != item.c_str() + item.size() || errno == ERANGE || !std::isfinite(v)) {
    throw UsageError(option + ": '" + item + "' is not a finite number (in '" + text + "')");
  }
  return v;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(sep, start);
    parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

}  // namespace

std::vector<double> parse_weights(const std::string& option, const std::string& text) {
  std::vector<double> w;
  for (const std::string& item : split(text, ',')) {
    const double v = parse_number(option, text, item);
    if (v < 0) throw UsageError(option + ": a weight must be >= 0, got '" + item + "' (in '" + text + "')");
    w.push_back(v);
  }
  return w;
}

std::vector<int> parse_joint_list(const std::string& option, const std::string& text) {
  std::vector<int> joints;
  for (const std::string& item : split(text, ',')) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || end != item.c_str() + item.size() || errno == ERANGE || v < 1 || v > 1000) {
      throw UsageError(option + ": '" + item + "' is not a joint number (1, 2, ...; in '" + text + "')");
    }
    for (int j : joints) {
      if (j == v) throw UsageError(option + ": joint " + item + " is named twice (in '" + text + "')");
    }
    joints.push_back(static_cast<int>(v));
  }
  return joints;
}

TimeWeightInterval parse_time_weight(const std::string& option, const std::string& text) {
  const auto parts = split(text, ':');
  if (parts.size() != 3) throw UsageError(option + ": expected T0:T1:W (seconds, seconds, weight), got '" + text + "'");
  TimeWeightInterval w{parse_number(option, text, parts[0]), parse_number(option, text, parts[1]),
                       parse_number(option, text, parts[2])};
  if (!(w.t0 < w.t1)) throw UsageError(option + ": T0 must be before T1, got '" + text + "'");
  if (w.weight < 0) throw UsageError(option + ": the weight must be >= 0, got '" + text + "'");
  return w;
}

EmOptions parse_em_options(const std::vector<std::string>& args) {
  EmOptions o;
  apps::CommandLine cli("tauguard-em");
  CLI::App& app = cli.app();
  app.add_option("--robot", o.robot_path);
  app.add_option("--urdf-overrides", o.urdf_overrides);
  app.add_option("--trajectory", o.trajectory_path);
  app.add_option("--model-band", o.band_path);
  app.add_option_function<std::string>("--joint-weights", [&](const std::string& v) { o.joint_weights = parse_weights("--joint-weights", v); });
  app.add_option_function<std::string>("--joints", [&](const std::string& v) { o.joints = parse_joint_list("--joints", v); });
  app.add_option_function<std::string>("--held-joints", [&](const std::string& v) { o.held_joints = parse_joint_list("--held-joints", v); });
  apps::repeatable(app.add_option_function<std::vector<std::string>>("--time-weight", [&](const std::vector<std::string>& texts) {
       for (const std::string& text : texts) {
         try {
           o.time_weight.add(parse_time_weight("--time-weight", text));
         } catch (const std::invalid_argument& e) {  // an overlap with an earlier interval
           throw UsageError("--time-weight " + text + ": " + e.what());
         }
         o.time_weight_texts.push_back(text);
       }
     }));
  app.add_option_function<std::string>("--step", [&](const std::string& text) {
    o.step = parse_number("--step", text, text);
    if (o.step <= 0) throw UsageError("--step: the step must be > 0 s, got '" + text + "'");
  });
  app.add_flag("--per-joint", o.per_joint);
  if (!cli.parse(args)) {
    o.help = true;
    return o;
  }
  if (o.robot_path.empty()) throw UsageError("--robot is required");
  if (o.trajectory_path.empty()) throw UsageError("--trajectory is required");
  return o;
}

}  // namespace tauguard::calibration
