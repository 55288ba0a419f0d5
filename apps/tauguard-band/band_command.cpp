#include "tauguard/apps/tauguard-band/band_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "tauguard/calibration/band/band_file.hpp"
#include "tauguard/apps/tauguard-band/band_options.hpp"
#include "tauguard/calibration/band/filter_catalogue.hpp"
#include "tauguard/calibration/band/friction_bound.hpp"
#include "tauguard/calibration/band/q_error_run.hpp"
#include "tauguard/calibration/band/startup_transient.hpp"
#include "tauguard/calibration/band/theta_bounds.hpp"
#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/formats/robot/model_band.hpp"

namespace tauguard::calibration::band {
namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Encoder counts are integers in practice; %.6g would print 2^20 as 1.04858e+06.
std::string counts(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

bool is_urdf(const std::string& path) { return path.size() > 5 && path.substr(path.size() - 5) == ".urdf"; }

// One value for every joint, or one per joint.
std::vector<double> per_joint(const char* option, const std::vector<double>& v, int n) {
  if (v.empty()) return std::vector<double>(static_cast<std::size_t>(n), 0.0);
  if (v.size() == 1) return std::vector<double>(static_cast<std::size_t>(n), v[0]);
  if (static_cast<int>(v.size()) != n) {
    throw UsageError(std::string(option) + ": " + std::to_string(v.size()) + " values given; expected 1 or " +
                     std::to_string(n) + " (one per joint)");
  }
  return v;
}

std::string pair_name(int i, int j) { return "qd" + std::to_string(i + 1) + "*qd" + std::to_string(j + 1); }

void print_row(std::ostream& out, const std::string& name, const ComponentMax& m, const std::string& unit) {
  char line[200];
  std::snprintf(line, sizeof line, "  %-12s %12.6g  %-10s at t = %8.3f s of trajectory %d\n", name.c_str(), m.value,
                unit.c_str(), m.t, m.trajectory + 1);
  out << line;
}

int run(const BandOptions& o, std::ostream& out) {
  if (!o.urdf_overrides.empty() && !is_urdf(o.robot_path)) {
    throw UsageError("--urdf-overrides: only for a URDF robot, got --robot " + o.robot_path);
  }
  const NamedFilter* filter = nullptr;
  try {
    filter = &filter_named(o.filter);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--filter: ") + e.what());
  }
  if (!std::filesystem::exists(o.robot_path)) throw UsageError("--robot: " + o.robot_path + ": no such file");
  const robot::RobotDescription robot =
      is_urdf(o.robot_path) ? robot::load_urdf(o.robot_path, o.urdf_overrides) : robot::load_yaml(o.robot_path);
  const int n = robot.dof();
  const std::vector<double> tau_l = per_joint("--tau-l-error", o.tau_l_error, n);
  const std::vector<double> b_d = per_joint("--b-d", o.b_d, n);
  std::vector<std::unique_ptr<sim::Trajectory>> trajectories;
  for (const std::string& path : o.trajectories) {
    if (!std::filesystem::exists(path)) throw UsageError("--trajectory: " + path + ": no such file");
    trajectories.push_back(sim::load_trajectory(path, robot));
  }
  // Only absolute bounds need the base parameter count, and with it the derivation.
  ThetaBounds theta;
  if (!o.theta_bounds_path.empty()) {
    const dynamics::DerivedModel model = dynamics::derive(robot);
    try {
      theta = load_theta_bounds(o.theta_bounds_path, robot.name, model.base.names);
    } catch (const ThetaBoundsError& e) {
      throw UsageError(std::string("--theta-bounds: ") + e.what());
    }
  }

  NoiseModel noise{o.encoder_counts, o.noise_sigma, o.seed};
  const double T = 1.0 / filter->rate_hz;
  const int transient = startup_transient_samples(*filter->design, T);
  FrictionBound friction(robot, {o.friction_uncertainty, o.friction_deadband});
  QErrorBounds all(n);
  out << "model-based band (thesis eq. 3.26, 3.27, 3.36; Table 3.1 procedure)\n";
  out << "robot:      " << robot.name << " (" << o.robot_path << "), " << n << " joints\n";
  out << "filter:     " << filter->name << " (order " << filter->order << ", " << num(filter->cutoff_hz) << " Hz at "
      << num(filter->rate_hz) << " Hz), the detector's estimate in double precision\n";
  out << "noise:      encoder " << (o.encoder_counts > 0 ? counts(o.encoder_counts) + " counts/rev" : std::string("none"))
      << ", white sigma " << num(o.noise_sigma) << " rad, seed " << o.seed << "\n";
  out << "transient:  " << transient << " samples (" << num(transient * T)
      << " s; the estimator's start-up decayed to 1e-6 of its peak)\n";
  for (std::size_t k = 0; k < trajectories.size(); ++k) {
    RunSettings s;
    s.filter = filter->design;
    s.sample_time = T;
    s.noise = noise;
    s.noise.seed = o.seed + k;
    s.skip_s = o.skip_s;
    s.trajectory_index = static_cast<int>(k);
    s.on_sample = [&friction](const double* qd_true, const double* qd_hat) { friction.add(qd_true, qd_hat); };
    const RunResult r = measure_q_errors(*trajectories[k], s);
    all.merge(r.bounds);
    out << "trajectory " << k + 1 << ": " << o.trajectories[k] << ", compared " << num(r.skipped_s) << " to "
        << num(r.end_s) << " s (" << r.samples << " samples; " << (r.starts_at_rest ? "starts at rest" : "starts in motion")
        << ")\n";
  }

  out << "\nB_Q, the largest |Q^_k - Q_k| (eq. 3.18) over the trajectories:\n";
  for (int i = 0; i < n; ++i) print_row(out, "qdd" + std::to_string(i + 1), all.qdd[static_cast<std::size_t>(i)], "rad/s^2");
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      print_row(out, pair_name(i, j), all.qd_products[static_cast<std::size_t>(pair_index(i, j, n))], "rad^2/s^2");
    }
  }
  for (int i = 0; i < n; ++i) {
    print_row(out, "qd" + std::to_string(i + 1) + "^2", all.qd_squares[static_cast<std::size_t>(i)], "rad^2/s^2");
  }
  out << "velocity errors (not in Q; max|qd~_i| max|qd~_j| is the thesis's Table 3.1 product form):\n";
  for (int i = 0; i < n; ++i) print_row(out, "qd" + std::to_string(i + 1), all.qd[static_cast<std::size_t>(i)], "rad/s");

  std::vector<double> constant(static_cast<std::size_t>(n));
  out << "\nper-joint constant of B_c (detector model_band_constant = |tau~_L| + |tau~_fr| + B_d, N m):\n";
  out << "joint   |tau~_L| (assumed)   |tau~_fr| (measured, u = " << num(o.friction_uncertainty)
      << ")   B_d (assumed)   recommended\n";
  for (int j = 0; j < n; ++j) {
    const auto u = static_cast<std::size_t>(j);
    constant[u] = tau_l[u] + friction.bound()[u] + b_d[u];
    char line[160];
    std::snprintf(line, sizeof line, "%5d   %18.6g   %29.6g   %13.6g   %11s\n", j + 1, tau_l[u], friction.bound()[u], b_d[u],
                  bound_text(constant[u]).c_str());
    out << line;
  }

  BandFileContent c;
  c.robot = robot.name;
  c.bounds = all;
  c.theta_relative = o.theta_bounds_path.empty();
  c.theta_relative_value = o.theta_relative;
  c.theta_absolute = theta.half_width;
  c.band_constant = constant;
  std::string trajectory_list;
  for (const auto& t : o.trajectories) trajectory_list += (trajectory_list.empty() ? "" : ", ") + t;
  c.header_lines = {
      "B_Q: largest |Q^ - Q| (eq. 3.18) of the detector's estimate, filter " + filter->name + ", noise: encoder " +
          counts(o.encoder_counts) + " counts/rev, white sigma " + num(o.noise_sigma) + " rad, seed " +
          std::to_string(o.seed),
      "  over " + trajectory_list,
      c.theta_relative ? "B_theta: relative " + num(o.theta_relative) + " (eq. 3.40)"
                       : "B_theta: absolute, confidence-interval half-widths of " + o.theta_bounds_path +
                             (theta.confidence > 0 ? " (level " + num(theta.confidence) + ")" : std::string()) +
                             ": " + theta.source,
  };
  c.source = "tauguard-band: B_Q measured with " + filter->name + " on " + std::to_string(o.trajectories.size()) +
             " trajectory file(s); B_theta " +
             (c.theta_relative ? num(o.theta_relative) + " relative" : std::string("from ") + o.theta_bounds_path);

  if (!o.out_path.empty()) {
    {
      std::ofstream f(o.out_path);
      if (!f) throw UsageError("--out: cannot write " + o.out_path);
      write_band_file(f, c);
      if (!f) throw std::runtime_error("writing " + o.out_path + " failed");
    }
    // The file must be what tauguard-gen accepts: read it back with codegen's own loader.
    (void)robot::load_model_band(o.out_path, robot, c.theta_absolute.size());
    out << "\nwrote " << o.out_path << " (tauguard-model-band-1; read back with load_model_band)\n";
  }
  return 0;
}

}  // namespace

int run_band_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    const BandOptions o = parse_band_options(args);
    if (o.help) {
      out << kBandUsage;
      return 0;
    }
    return run(o, out);
  } catch (const UsageError& e) {
    err << "tauguard-band: " << e.what() << "\nRun 'tauguard-band --help' for usage.\n";
    return 2;
  } catch (const robot::DescriptionError& e) {
    err << "tauguard-band: " << e.what() << "\n";
    return 2;
  } catch (const sim::TrajectoryFileError& e) {
    err << "tauguard-band: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "tauguard-band: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace tauguard::calibration::band
