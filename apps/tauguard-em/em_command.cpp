#include "tauguard/apps/tauguard-em/em_command.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/apps/tauguard-em/em_options.hpp"
#include "tauguard/calibration/metric/estimation_metric.hpp"
#include "tauguard/calibration/metric/metric_integrand.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/formats/robot/model_band.hpp"

namespace tauguard::calibration {
namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

bool is_urdf(const std::string& path) { return path.size() > 5 && path.substr(path.size() - 5) == ".urdf"; }

void check_joint_numbers(const char* option, const std::vector<int>& joints, int n, const std::string& robot_path) {
  for (int j : joints) {
    if (j > n) {
      throw UsageError(std::string(option) + ": joint " + std::to_string(j) + " does not exist (" + robot_path +
                       " has joints 1.." + std::to_string(n) + ")");
    }
  }
}

std::string joint_list(const std::vector<int>& joints) {
  std::string s;
  for (int j : joints) s += (s.empty() ? "" : " ") + std::to_string(j);
  return s;
}

// The w_j: the given weights (or 1), times 0 for joints that --joints leaves out.
Eigen::VectorXd joint_weights(const EmOptions& o, int n, const std::string& robot_path) {
  Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
  if (!o.joint_weights.empty()) {
    if (static_cast<int>(o.joint_weights.size()) != n) {
      throw UsageError("--joint-weights: " + std::to_string(o.joint_weights.size()) + " weights given, but " +
                       robot_path + " has " + std::to_string(n) + " joints");
    }
    for (int j = 0; j < n; ++j) w(j) = o.joint_weights[static_cast<std::size_t>(j)];
  }
  if (o.joints) {
    Eigen::VectorXd mask = Eigen::VectorXd::Zero(n);
    for (int j : *o.joints) mask(j - 1) = 1.0;
    w = w.cwiseProduct(mask);
  }
  return w;
}

void print_result(std::ostream& out, const EmOptions& o, const dynamics::DerivedModel& model,
                  const robot::ModelBand& band, const std::string& band_path, const MetricResult& r) {
  const auto& robot = model.robot;
  const int n = robot.dof();
  out << "estimation metric EM[q] (thesis eq. 3.28, 3.32)\n";
  out << "robot:         " << robot.name << " (" << o.robot_path << "), " << n << " joints, "
      << model.base.independent.size() << " base parameters\n";
  out << "trajectory:    " << o.trajectory_path << ", " << num(r.t_start) << " to " << num(r.t_end) << " s\n";
  out << "model band:    " << band_path << " (B_Theta: "
      << (band.theta_is_relative ? num(100 * band.theta_relative) + " % of |theta_hat|" : std::string("absolute"))
      << ")\n";
  out << "joint weights:";
  for (int j = 0; j < n; ++j) out << " " << num(r.joint_weights(j));
  out << "\n";
  out << "held joints:   "
      << (o.held_joints.empty() ? std::string("none") : joint_list(o.held_joints) + " (B_Q of their rates set to 0)")
      << "\n";
  out << "time weight:   1";
  if (o.time_weight_texts.empty()) {
    out << " throughout\n";
  } else {
    out << " except";
    for (const auto& t : o.time_weight_texts) out << " " << t;
    out << " (T0:T1:W)\n";
  }
  out << "integration:   composite trapezoid, " << r.steps << " steps of at most " << num(o.step) << " s\n\n";
  out << "EM = " << num(r.em) << " N m s\n";
  out << "  B_Q term     = " << num(r.q_term) << " N m s (velocity and acceleration estimation errors)\n";
  out << "  B_Theta term = " << num(r.theta_term) << " N m s (base parameter errors)\n";
  if (!o.per_joint) return;
  out << "\nper joint (w_j and w_t applied; the columns sum to the terms above):\n";
  out << "joint  name        weight     B_Q term  B_Theta term           EM\n";
  for (int j = 0; j < n; ++j) {
    char line[160];
    std::snprintf(line, sizeof line, "%5d  %-10s %7.4g %12.6g  %12.6g %12.6g\n", j + 1,
                  robot.joints[static_cast<std::size_t>(j)].name.c_str(), r.joint_weights(j), r.q_term_joint(j),
                  r.theta_term_joint(j), r.q_term_joint(j) + r.theta_term_joint(j));
    out << line;
  }
}

int run(const EmOptions& o, std::ostream& out, std::ostream& err) {
  if (!o.urdf_overrides.empty() && !is_urdf(o.robot_path)) {
    throw UsageError("--urdf-overrides: only for a URDF robot, got --robot " + o.robot_path);
  }
  const robot::RobotDescription robot =
      is_urdf(o.robot_path) ? robot::load_urdf(o.robot_path, o.urdf_overrides) : robot::load_yaml(o.robot_path);
  const int n = robot.dof();
  // Joint numbers first: joint_weights indexes with them.
  if (o.joints) check_joint_numbers("--joints", *o.joints, n, o.robot_path);
  check_joint_numbers("--held-joints", o.held_joints, n, o.robot_path);
  const Eigen::VectorXd weights = joint_weights(o, n, o.robot_path);

  std::string band_path = o.band_path;
  if (band_path.empty()) {
    band_path = robot::default_model_band_path(o.robot_path);
    if (band_path.empty() || !std::filesystem::exists(band_path)) {
      throw UsageError("--model-band: no band file given and none beside " + o.robot_path +
                       (band_path.empty() ? std::string(" (a URDF has no default)") : " (looked for " + band_path + ")"));
    }
  }
  // Before the derivation, so that a bad trajectory file is reported at once.
  const std::unique_ptr<sim::Trajectory> trajectory = sim::load_trajectory(o.trajectory_path, robot);
  for (const auto& w : o.time_weight.intervals()) {
    if (w.t1 <= 0 || w.t0 >= trajectory->duration()) {
      err << "tauguard-em: warning: --time-weight " << num(w.t0) << ":" << num(w.t1) << ":" << num(w.weight)
          << " lies outside the trajectory's 0 to " << num(trajectory->duration()) << " s\n";
    }
  }

  const dynamics::DerivedModel model = dynamics::derive(robot);
  const robot::ModelBand band = robot::load_model_band(band_path, robot, model.base.independent.size());
  MetricBounds bounds = bounds_from_band(band, model);
  std::vector<int> held0;
  for (int j : o.held_joints) held0.push_back(j - 1);
  zero_rate_bounds(bounds, model.piece_factors, held0);

  MetricIntegrand integrand(model, std::move(bounds));
  MetricOptions mo;
  mo.joint_weights = weights;
  mo.time_weight = o.time_weight;
  mo.step = o.step;
  const MetricResult r = estimation_metric(integrand, *trajectory, mo);
  print_result(out, o, model, band, band_path, r);
  return 0;
}

}  // namespace

int run_em_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    const EmOptions o = parse_em_options(args);
    if (o.help) {
      out << kEmUsage;
      return 0;
    }
    return run(o, out, err);
  } catch (const UsageError& e) {
    err << "tauguard-em: " << e.what() << "\nRun 'tauguard-em --help' for usage.\n";
    return 2;
  } catch (const robot::DescriptionError& e) {  // robot or band file
    err << "tauguard-em: " << e.what() << "\n";
    return 2;
  } catch (const sim::TrajectoryFileError& e) {
    err << "tauguard-em: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "tauguard-em: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace tauguard::calibration
