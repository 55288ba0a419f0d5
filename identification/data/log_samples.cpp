#include "tauguard/identification/data/log_samples.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "tauguard/identification/data/differentiation.hpp"

namespace tauguard::identification {

int first_data_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("t,", 0) == 0) return n + 1;
  }
  return 0;
}

namespace {
std::string number(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}
}  // namespace

Samples prepare_samples(const calibration::Log& log, const RobotModel& robot, const SamplePreparation& o) {
  const int n = log.dof();
  const int rows = log.rows();
  if (n != robot.dof) {
    throw DataError(log.file + ": " + std::to_string(n) + " joints, robot " + robot.name + " has " + std::to_string(robot.dof));
  }
  if (o.torque == TorqueSource::sensor && !log.header.has_tau_s) {
    throw DataError(log.file + ": --torque sensor asked for, but the log has no tau_s columns (use --torque commanded)");
  }
  if (o.downsample < 1) throw DataError("--downsample " + std::to_string(o.downsample) + ": must be at least 1");
  const std::vector<double>& tau_raw = o.torque == TorqueSource::sensor ? log.tau_s : log.tau_m;
  const char* prefix = o.torque == TorqueSource::sensor ? "tau_s" : "tau_m";

  // Clipped torques are not the model's torques: reject rather than fit them.
  const int line0 = first_data_line(log.file);
  for (int k = 0; k < rows; ++k) {
    for (int j = 0; j < n; ++j) {
      const double v = tau_raw[static_cast<std::size_t>(k * n + j)];
      const double limit = robot.torque_limit[static_cast<std::size_t>(j)];
      if (std::abs(v) >= o.clip_fraction * limit) {
        throw DataError(log.file + ":" + (line0 ? std::to_string(line0 + k) : "row " + std::to_string(k + 1)) +
                        ": column " + prefix + std::to_string(j + 1) + ": value " + number(v) + " N m is at " +
                        number(100.0 * std::abs(v) / limit) + " % of the torque limit " + number(limit) +
                        " N m (clipped or saturated torques do not follow the model; cut this part of the log)");
      }
    }
  }

  LowPass lp;
  lp.order = o.filter_order;
  lp.cutoff_hz = o.cutoff_hz;
  lp.rate_hz = 1.0 / log.header.control_period_s;
  const double edge_s = o.edge_s < 0 ? 3.0 / o.cutoff_hz : o.edge_s;
  const int edge = std::max(1, static_cast<int>(std::ceil(edge_s / log.header.control_period_s)));
  if (rows <= 2 * edge + 2) {
    throw DataError(log.file + ": " + std::to_string(rows) + " rows, fewer than the " + std::to_string(2 * edge + 2) +
                    " that the filter's edges (" + number(edge_s) + " s at each end) take");
  }
  Samples s;
  s.source = log.file;
  s.dof = n;
  std::vector<std::vector<double>> q(n), qd(n), qdd(n), tau(n), tau_dot(n);
  std::vector<double> column(static_cast<std::size_t>(rows));
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < rows; ++k) column[static_cast<std::size_t>(k)] = log.q[static_cast<std::size_t>(k * n + j)];
    q[j] = zero_phase_filter(column, lp);
    const Derivatives d = central_differences(q[j], log.header.control_period_s);
    qd[j] = d.qd;
    qdd[j] = d.qdd;
    for (int k = 0; k < rows; ++k) column[static_cast<std::size_t>(k)] = tau_raw[static_cast<std::size_t>(k * n + j)];
    tau[j] = zero_phase_filter(column, lp);
    // d/dt of the filtered torque, for eq. 2.12's elasticity columns (the same central
    // difference as qd, so that it stays aligned with q's derivatives).
    tau_dot[j] = central_differences(tau[j], log.header.control_period_s).qd;
  }
  for (int k = edge; k < rows - edge; k += o.downsample) {
    s.t.push_back(log.t[static_cast<std::size_t>(k)]);
    for (int j = 0; j < n; ++j) {
      s.q.push_back(q[j][static_cast<std::size_t>(k)]);
      s.qd.push_back(qd[j][static_cast<std::size_t>(k - 1)]);  // derivatives start at sample 1
      s.qdd.push_back(qdd[j][static_cast<std::size_t>(k - 1)]);
      s.tau.push_back(tau[j][static_cast<std::size_t>(k)]);
      s.tau_dot.push_back(tau_dot[j][static_cast<std::size_t>(k - 1)]);
    }
  }
  return s;
}

}  // namespace tauguard::identification
