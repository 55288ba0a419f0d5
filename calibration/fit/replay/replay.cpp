#include "tauguard/calibration/fit/replay/replay.hpp"

#include <memory>
#include <sstream>

#include "tauguard/firmware/detector/detector.hpp"
#include "tauguard/firmware/detector/lag.hpp"
#include "tauguard/formats/calibration/calibration_apply.hpp"
#include "tauguard/firmware/detector/shipped_filters.hpp"
#include "tauguard/calibration/fit/replay/robots.hpp"
#include "tauguard/formats/robot/payload.hpp"

namespace tauguard::calibration {
namespace {

namespace det = ::tauguard::detector;
using A = det::DoubleArith;

// The generated filters by the names scenes use (detector.velocity_filter).
const det::SosDesign& filter_named(const std::string& name) {
  if (const det::SosDesign* d = det::shipped_filter(name)) return *d;
  throw std::invalid_argument("unknown velocity filter '" + name + "' (" + std::string(det::kShippedFilterNames) + ")");
}

std::vector<double> gains_from_text(const std::string& text, int dof, const std::string& where) {
  std::istringstream in(text);
  std::vector<double> g;
  std::string item;
  while (std::getline(in, item, ',')) g.push_back(std::stod(item));
  if (static_cast<int>(g.size()) != dof) {
    throw std::invalid_argument(where + ": observer_gain: " + std::to_string(g.size()) + " values for " + std::to_string(dof) + " joints");
  }
  return g;
}

// The detector's lookup (Detector::velocity_bin, detector.hpp): the nearest bin of qd,
// clamped to the table, in the same arithmetic on the same constants. A test checks that
// the detector's velocity band equals the one rebuilt from these bins.
template <int N>
int velocity_bin(const det::Config<A, N>& c, double qd) {
  fx::Status st{};
  const int half = c.velocity_bins / 2;
  const A::Signal limit = A::from_int(half + 1);
  A::Signal x = A::scale(qd, c.inv_bin_width, st);
  if (A::less(limit, x)) x = limit;
  if (A::less(x, A::neg(limit, st))) x = A::neg(limit, st);
  const int b = A::round_index(x) + half;
  return b < 0 ? 0 : (b > c.velocity_bins - 1 ? c.velocity_bins - 1 : b);
}

template <class Model>
Series replay_typed(const Log& log, const det::Parameters<Model::kDof>& defaults, const Calibration* cal,
                    const ReplayOptions& o, ReplaySetup* setup) {
  constexpr int N = Model::kDof;
  if (log.dof() != N) {
    throw std::invalid_argument(log.file + ": " + std::to_string(log.dof()) + " joints in the log, robot '" + log.header.robot +
                                "' has " + std::to_string(N));
  }
  auto p = std::make_unique<det::Parameters<N>>(defaults);
  p->sample_time = log.header.control_period_s;
  const std::string filter = !o.velocity_filter.empty() ? o.velocity_filter : log.header.meta("velocity_filter");
  if (!filter.empty()) p->velocity_filter = p->acceleration_filter = filter_named(filter);
  // The run's tool, which the detector's model took as its payload (docs/calibration.md).
  if (const std::string tool = log.header.meta("tool"); !tool.empty()) {
    p->payload = robot::payload_from_text(tool, log.file + ": header 'tool'");
  }
  std::vector<double> gains = o.observer_gain;
  if (gains.empty() && !log.header.meta("observer_gain").empty()) {
    gains = gains_from_text(log.header.meta("observer_gain"), N, log.file);
  }
  if (!gains.empty()) {
    if (static_cast<int>(gains.size()) != N) throw std::invalid_argument("observer_gain: expected " + std::to_string(N) + " values");
    for (int j = 0; j < N; ++j) p->observer_gain[j] = gains[static_cast<std::size_t>(j)];
  }
  // No family decides here: the band edges are computed for every family anyway, and the
  // model-based band (the expensive part of a step) is skipped when it is disabled, so it
  // is enabled only when asked for (its crossings decide nothing in a replay either).
  for (auto& row : p->enabled) {
    for (bool& e : row) e = false;
  }
  if (o.model_based) {
    for (int j = 0; j < N; ++j) p->enabled[static_cast<int>(det::Family::kModelBased)][j] = true;
  }
  if (cal != nullptr) {
    apply_calibration(*cal, log.header.robot, *p);
    check_calibration_matches(*cal, *p);
  }
  if (setup != nullptr) {
    setup->sample_time = p->sample_time;
    setup->observer_gain.assign(p->observer_gain, p->observer_gain + N);
    setup->velocity_filter = filter;
  }
  const auto config = std::make_unique<det::Config<A, N>>(det::quantize<A>(*p));
  auto detector = std::make_unique<det::Detector<A, Model>>(*config);
  // The thresholds' lags as the detector steps them (detector.hpp, run_observers): the
  // same recursion and constants on the same per-cycle inputs, kept here because Output
  // carries only their weighted sum.
  det::Lag<A> friction_lag[N] = {}, sign_lag[N] = {};

  Series s;
  s.file = log.file;
  s.has_r_s = p->has_torque_sensors && log.header.has_tau_s;
  s.has_model_band = o.model_based;
  s.resize(log.rows(), N);
  s.velocity_bins = p->velocity_bins;
  s.velocity_bin_width = p->velocity_bin_width;
  s.lag_phi.assign(config->lag_phi, config->lag_phi + N);
  s.lag_input.assign(config->lag_input, config->lag_input + N);
  typename det::Detector<A, Model>::InputT in;
  fx::Status st{};
  for (int k = 0; k < log.rows(); ++k) {
    in.sequence = static_cast<std::uint32_t>(k + 1);
    for (int j = 0; j < N; ++j) {
      const auto i = static_cast<std::size_t>(k * N + j);
      in.q[j] = log.q[i];
      in.tau_m[j] = log.tau_m[i];
      in.tau_s[j] = log.header.has_tau_s ? log.tau_s[i] : 0.0;
    }
    const auto& out = detector->step(in);
    s.t[static_cast<std::size_t>(k)] = log.t[static_cast<std::size_t>(k)];
    for (int j = 0; j < N; ++j) {
      const auto i = static_cast<std::size_t>(k * N + j);
      s.q[i] = log.q[i];
      s.qd[i] = out.qd[j];
      s.r[i] = out.r[j];
      s.r_s[i] = out.r_s[j];
      s.tau_c[i] = out.tau_c[j];
      s.h[i] = out.h[j];
      s.tau_fr[i] = out.tau_fr[j];
      const double sign = A::unit(A::sign(out.qd[j]));
      s.friction_lag[i] = k == 0 ? friction_lag[j].start(out.tau_fr[j])
                                 : friction_lag[j].step(config->lag_input[j], out.tau_fr[j], st);
      s.sign_lag[i] = k == 0 ? sign_lag[j].start(sign) : sign_lag[j].step(config->lag_input[j], sign, st);
      s.bin[i] = velocity_bin(*config, out.qd[j]);
      if (s.has_r_s) s.sensor_motor_gap[i] = (log.tau_s[i] - out.tau_fr_link[j]) - (log.tau_m[i] - out.tau_fr[j]);
      for (int f = 0; f < kNumBands; ++f) {
        s.lower[f][i] = out.lower[f][j];
        s.upper[f][i] = out.upper[f][j];
      }
    }
  }
  return s;
}

}  // namespace

const std::vector<double>& Series::residual(Band b) const {
  switch (det::family_residual(b)) {
    case det::Residual::kDirect:
      return tau_c;
    case det::Residual::kSensor:
      return r_s;
    case det::Residual::kMotor:
      break;
  }
  return r;
}

bool Series::has_band(Band b) const {
  switch (det::family_residual(b)) {
    case det::Residual::kDirect:
      return has_model_band;
    case det::Residual::kSensor:
      return has_r_s;
    case det::Residual::kMotor:
      break;
  }
  return true;
}

void Series::resize(int n_rows, int n_dof) {
  rows = n_rows;
  dof = n_dof;
  const auto n = static_cast<std::size_t>(n_rows * n_dof);
  t.assign(static_cast<std::size_t>(n_rows), 0.0);
  for (auto* v : {&q, &qd, &r, &r_s, &tau_c, &h, &tau_fr, &friction_lag, &sign_lag, &sensor_motor_gap}) v->assign(n, 0.0);
  bin.assign(n, 0);
  for (int b = 0; b < kNumBands; ++b) {
    lower[b].assign(n, 0.0);
    upper[b].assign(n, 0.0);
  }
}

RobotDefaults robot_defaults(const std::string& robot) {
  return visit_robot(robot, [&](auto model, const auto& p) {
    constexpr int N = decltype(model)::type::kDof;
    RobotDefaults d;
    d.robot = robot;
    d.dof = N;
    d.has_torque_sensors = p.has_torque_sensors;
    for (int j = 0; j < N; ++j) {
      d.observer_gain.push_back(p.observer_gain[j]);
      // Every family's numbers and choices (a table is not a default worth reporting).
      JointCalibration k;
      det::for_each_family([&]<class F>() {
        const auto members = F::parameters(p);
        det::for_each_parameter_index<F>([&](auto index) {
          constexpr std::size_t i = decltype(index)::value;
          constexpr det::ParamInfo info = F::kParams[i];
          if constexpr (info.kind == det::ParamKind::kChoice) {
            k.set_choice(F::kName, info.name, std::get<i>(members)[j]);
          } else if constexpr (info.kind != det::ParamKind::kTable) {
            k.set_number(F::kName, info.name, std::get<i>(members)[j]);
          }
        });
      });
      d.joints.push_back(k);
    }
    return d;
  });
}

Series replay(const Log& log, const Calibration* calibration, const ReplayOptions& options, ReplaySetup* setup) {
  return visit_robot(log.header.robot, [&](auto model, const auto& defaults) {
    return replay_typed<typename decltype(model)::type>(log, defaults, calibration, options, setup);
  });
}

}  // namespace tauguard::calibration
