#include "tauguard/calibration/band/startup_transient.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "tauguard/calibration/band/detector_estimator.hpp"

namespace tauguard::calibration::band {

int startup_transient_samples(const detector::SosDesign& filter, double sample_time, double tolerance) {
  constexpr int kMaxSamples = 1000000;
  // Long enough to see the peak and the decay; doubled until the tail is quiet.
  for (int length = 4096; length <= kMaxSamples; length *= 2) {
    std::vector<double> e_qd(static_cast<std::size_t>(length)), e_qdd(static_cast<std::size_t>(length));
    const auto fresh = make_detector_estimator(1, filter, sample_time);
    for (int k = 0; k < length; ++k) {
      const double q = k * sample_time;  // 1 rad/s from t = 0
      double qd = 0, qdd = 0;
      fresh->step(&q, &qd, &qdd);
      e_qd[static_cast<std::size_t>(k)] = std::abs(qd - 1.0);
      e_qdd[static_cast<std::size_t>(k)] = std::abs(qdd);
    }
    const double peak_qd = *std::max_element(e_qd.begin(), e_qd.end());
    const double peak_qdd = *std::max_element(e_qdd.begin(), e_qdd.end());
    int last = 0;  // the last sample above the tolerance, in either signal
    for (int k = 0; k < length; ++k) {
      const auto u = static_cast<std::size_t>(k);
      if (e_qd[u] > tolerance * peak_qd || e_qdd[u] > tolerance * peak_qdd) last = k;
    }
    // A quiet last quarter: the decay is over, not a zero crossing of an oscillation.
    if (last < 3 * length / 4) return last + 1;
  }
  throw std::runtime_error("the filter's start-up transient has not decayed within 10^6 samples");
}

}  // namespace tauguard::calibration::band
