#include "tauguard/identification/excitation/fourier_excitation.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

namespace tauguard::identification {
namespace {

struct Problem {
  const RobotModel* robot;
  const ColumnLayout* layout;
  const FourierSearch* s;
  std::vector<int> moving;
  sim::Vec q0;
  int evaluations = 0;
};

// The coefficients of a search vector: per moving joint, a_2..a_L then b_2..b_L; harmonic 1
// from the rest conditions; then each joint scaled to its tightest limit.
sim::FourierOptions build(const Problem& p, const std::vector<double>& x) {
  const int L = p.s->harmonics, n = p.robot->dof;
  sim::FourierOptions o;
  o.base_frequency_hz = p.s->base_frequency_hz;
  o.periods = 1;
  o.q0 = p.q0;
  o.a.assign(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(L), 0.0));
  o.b = o.a;
  std::size_t k = 0;
  for (int j : p.moving) {
    for (int l = 1; l < L; ++l) o.a[static_cast<std::size_t>(j)][static_cast<std::size_t>(l)] = x[k++];
    for (int l = 1; l < L; ++l) o.b[static_cast<std::size_t>(j)][static_cast<std::size_t>(l)] = x[k++];
  }
  sim::impose_rest_at_start(o.a, o.b);
  // Peaks of one period on a grid of 2000 points (the highest harmonic has L periods in it).
  const sim::FourierTrajectory t(o);
  std::vector<double> dev(static_cast<std::size_t>(n), 0.0), vel = dev, acc = dev;
  const double period = 1.0 / o.base_frequency_hz;
  for (int i = 1; i < 2000; ++i) {
    const sim::Reference r = t.at(period * i / 2000.0);
    for (int j : p.moving) {
      const auto u = static_cast<std::size_t>(j);
      dev[u] = std::max(dev[u], std::fabs(r.q[j] - p.q0[j]));
      vel[u] = std::max(vel[u], std::fabs(r.qd[j]));
      acc[u] = std::max(acc[u], std::fabs(r.qdd[j]));
    }
  }
  for (int j : p.moving) {
    const auto u = static_cast<std::size_t>(j);
    const double range = 0.5 * (p.robot->position_max[u] - p.robot->position_min[u]) - p.s->margin_rad;
    double scale = std::numeric_limits<double>::infinity();
    if (dev[u] > 0) scale = std::min(scale, range / dev[u]);
    if (vel[u] > 0) scale = std::min(scale, p.s->speed_fraction * p.robot->velocity_limit[u] / vel[u]);
    if (acc[u] > 0) scale = std::min(scale, p.s->speed_fraction * p.robot->acceleration_limit[u] / acc[u]);
    if (!std::isfinite(scale)) scale = 0;  // a joint whose search vector is all zero
    scale *= 0.995;  // the peaks are sampled: keep half a percent below the limit
    for (int l = 0; l < L; ++l) {
      o.a[u][static_cast<std::size_t>(l)] *= scale;
      o.b[u][static_cast<std::size_t>(l)] *= scale;
    }
  }
  return o;
}

double condition(const Problem& p, const sim::FourierOptions& o) {
  const sim::FourierTrajectory t(o);
  return excitation_quality(*p.robot, *p.layout, t, p.s->sample_dt).condition_number;
}

double objective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  auto& p = *static_cast<Problem*>(data);
  ++p.evaluations;
  const double c = condition(p, build(p, x));
  return std::isfinite(c) ? std::log(c) : 1e3;  // an unexcited parameter: far worse than any finite
}

}  // namespace

FourierSearchResult search_fourier_excitation(const RobotModel& robot, const ColumnLayout& layout, const FourierSearch& s) {
  if (s.harmonics < 2) throw std::invalid_argument("--harmonics: at least 2 (harmonic 1 is fixed by starting at rest)");
  if (!(s.base_frequency_hz > 0)) throw std::invalid_argument("--base-frequency-hz: must be positive");
  if (s.periods < 1) throw std::invalid_argument("--periods: at least 1");
  if (!(s.speed_fraction > 0 && s.speed_fraction <= 1)) throw std::invalid_argument("--speed-fraction: must be in (0, 1]");
  if (s.max_evaluations < 1) throw std::invalid_argument("--evaluations: at least 1");
  Problem p{&robot, &layout, &s, s.joints, sim::Vec::Zero(robot.dof)};
  if (p.moving.empty()) {
    for (int j = 0; j < robot.dof; ++j) p.moving.push_back(j);
  }
  for (int j = 0; j < robot.dof; ++j) {
    const auto u = static_cast<std::size_t>(j);
    p.q0[j] = 0.5 * (robot.position_min[u] + robot.position_max[u]);
    if (0.5 * (robot.position_max[u] - robot.position_min[u]) <= s.margin_rad &&
        std::count(p.moving.begin(), p.moving.end(), j)) {
      throw std::invalid_argument("joint " + std::to_string(j + 1) + ": the margin leaves no range");
    }
  }
  const std::size_t dim = p.moving.size() * 2 * static_cast<std::size_t>(s.harmonics - 1);
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(dim);
  for (double& v : x) v = u(rng);
  const std::vector<double> x0 = x;

  FourierSearchResult r;
  r.start = excitation_quality(robot, layout, sim::FourierTrajectory(build(p, x0)), s.sample_dt);
  nlopt::opt opt(nlopt::LN_SBPLX, static_cast<unsigned>(dim));
  opt.set_lower_bounds(std::vector<double>(dim, -1.0));
  opt.set_upper_bounds(std::vector<double>(dim, 1.0));
  opt.set_min_objective(objective, &p);
  opt.set_maxeval(s.max_evaluations);
  opt.set_xtol_rel(1e-4);
  double best = 0;
  try {
    opt.optimize(x, best);
  } catch (const nlopt::roundoff_limited&) {
    // Subplex stopped on rounding: x holds the best point found, which is what we want.
  }
  r.evaluations = p.evaluations;
  r.options = build(p, x);
  r.best = excitation_quality(robot, layout, sim::FourierTrajectory(r.options), s.sample_dt);
  if (!(r.best.condition_number <= r.start.condition_number)) {  // never worse than the start
    r.options = build(p, x0);
    r.best = r.start;
  }
  r.options.periods = s.periods;
  return r;
}

std::string fourier_trajectory_file(const RobotModel& robot, const FourierSearch& s, const FourierSearchResult& r) {
  const sim::FourierOptions& o = r.options;
  std::ostringstream c;
  c.precision(17);
  c << "Excitation for identification (tauguard-excitation --kind fourier): a finite Fourier series of " << s.harmonics
    << " harmonics on " << o.base_frequency_hz << " Hz, " << o.periods << " periods, optimised (NLopt Subplex, "
    << r.evaluations << " evaluations, seed " << s.seed << ") for the condition number of the column-scaled regressor: "
    << r.start.condition_number << " at the start, " << r.best.condition_number << " written. Within " << s.margin_rad
    << " rad of the position limits and " << s.speed_fraction << " of the velocity and acceleration limits.";
  return sim::fourier_file(robot.name, robot.dof, o, c.str());
}

}  // namespace tauguard::identification
