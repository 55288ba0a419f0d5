#include "tauguard/calibration/band/q_error_run.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/calibration/band/detector_estimator.hpp"
#include "tauguard/calibration/band/startup_transient.hpp"

namespace tauguard::calibration::band {
namespace {

// "At rest": what the filters' rest state (zero velocity, zero acceleration) matches.
bool starts_at_rest(const sim::Trajectory& tr) {
  const sim::Reference r = tr.at(0.0);
  constexpr double kRest = 1e-12;
  return r.qd.cwiseAbs().maxCoeff() <= kRest && r.qdd.cwiseAbs().maxCoeff() <= kRest;
}

}  // namespace

RunResult measure_q_errors(const sim::Trajectory& tr, const RunSettings& s) {
  if (s.filter == nullptr) throw std::invalid_argument("measure_q_errors: no filter");
  if (s.skip_s && !(*s.skip_s >= 0)) {
    throw std::invalid_argument("the skipped start must be >= 0 s, got " + std::to_string(*s.skip_s));
  }
  const int n = tr.dof();
  const double T = s.sample_time;
  const auto est = make_detector_estimator(n, *s.filter, T);
  PositionNoise noise(s.noise);
  const int transient = startup_transient_samples(*s.filter, T);

  RunResult r;
  r.bounds = QErrorBounds(n);
  r.starts_at_rest = starts_at_rest(tr);
  r.skipped_s = s.skip_s ? *s.skip_s : (r.starts_at_rest ? 0.0 : transient * T);
  r.end_s = tr.duration() + transient * T;
  // Sample k at t = k T, as the detector's cycles; the last one at or before end_s.
  const long last = static_cast<long>(std::floor(r.end_s / T + 1e-9));
  std::vector<double> q(static_cast<std::size_t>(n)), qd(q.size()), qdd(q.size()), qd_true(q.size()),
      qdd_true(q.size());
  for (long k = 0; k <= last; ++k) {
    const double t = static_cast<double>(k) * T;
    const sim::Reference ref = tr.at(t);
    for (int j = 0; j < n; ++j) {
      const auto u = static_cast<std::size_t>(j);
      q[u] = noise.measure(ref.q(j));
      qd_true[u] = ref.qd(j);
      qdd_true[u] = ref.qdd(j);
    }
    est->step(q.data(), qd.data(), qdd.data());
    if (t + 1e-12 < r.skipped_s) continue;
    r.bounds.add(qd.data(), qdd.data(), qd_true.data(), qdd_true.data(), t, s.trajectory_index);
    if (s.on_sample) s.on_sample(qd_true.data(), qd.data());
    ++r.samples;
  }
  return r;
}

}  // namespace tauguard::calibration::band
