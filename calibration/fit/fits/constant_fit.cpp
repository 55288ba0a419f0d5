// The constant bands (eq. 5.32): beta is the largest collision-free |r| plus the margin.
#include <cmath>

#include "tauguard/calibration/fit/fits/fit.hpp"

namespace tauguard::calibration {

void fit_constant(const std::vector<Series>& training, double margin, double margin_sensor, JointFit& out) {
  const int j = out.joint;
  for (const Series& s : training) {
    out.has_sensor = s.has_r_s;
    for (int k = 0; k < s.rows; ++k) {
      out.r_peak = std::max(out.r_peak, std::fabs(s.at(s.r, k, j)));
      if (s.has_r_s) out.r_s_peak = std::max(out.r_s_peak, std::fabs(s.at(s.r_s, k, j)));
    }
  }
  out.beta = (1 + margin) * out.r_peak;
  out.beta_s = (1 + margin_sensor) * out.r_s_peak;
}

}  // namespace tauguard::calibration
