// The model-based band's per-joint constant (eq. 3.36's |tau~_L| + |tau~_fr| + B_d) from
// collision-free replays, the way the constant band's beta is fitted (eq. 5.32): the
// smallest constant c_j >= 0 with which the band covers the direct estimate with the
// margin at every training cycle,
//   c_j = max(0, max_k ((1 + margin) |tau_c,j[k]| - B_gen,j[k])),
// where B_gen = B_c - c0 is the generated band alone (the replay ran with the defaults'
// constant c0). The torque measurement's error, the friction model's error and the
// unmodelled disturbance are then measured together, as what the generated B_Q~ and
// B_Theta~ terms leave uncovered; they cannot be told apart from collision-free data.
#include <algorithm>
#include <cmath>

#include "tauguard/calibration/fit/fits/fit.hpp"

namespace tauguard::calibration {

void fit_model_based(const std::vector<Series>& training, double c0, double margin, JointFit& out) {
  const int j = out.joint;
  const auto b = static_cast<std::size_t>(Band::kModelBased);
  bool any = false;
  for (const Series& s : training) {
    if (!s.has_model_band) return;  // every log must have been replayed with it
    any = true;
    for (int k = 0; k < s.rows; ++k) {
      const double tau_c = std::fabs(s.at(s.tau_c, k, j));
      const double generated = s.at(s.upper[b], k, j) - c0;
      out.tau_c_peak = std::max(out.tau_c_peak, tau_c);
      out.model_band_constant = std::max(out.model_band_constant, (1 + margin) * tau_c - generated);
    }
  }
  out.model_based_fitted = any;
}

}  // namespace tauguard::calibration
