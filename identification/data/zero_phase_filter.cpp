#include "tauguard/identification/data/zero_phase_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tauguard/codegen/filters/butterworth.hpp"

namespace tauguard::identification {

namespace {

// One pass of the cascade (direct form II transposed) in place, each section started in
// its steady state for the constant input x[0] (unit DC gain: output x[0] too).
void run_cascade(const std::vector<detector::SosSection>& sections, std::vector<double>& x) {
  for (const auto& s : sections) {
    const double x0 = x.front();
    double z2 = (s.b2 - s.a2) * x0;
    double z1 = (s.b1 - s.a1) * x0 + z2;
    for (double& v : x) {
      const double in = v;
      const double out = s.b0 * in + z1;
      z1 = s.b1 * in - s.a1 * out + z2;
      z2 = s.b2 * in - s.a2 * out;
      v = out;
    }
  }
}

}  // namespace

std::vector<double> zero_phase_filter(const std::vector<double>& x, const LowPass& filter) {
  if (x.size() < 2) throw std::invalid_argument("zero-phase filter: a record of " + std::to_string(x.size()) + " samples");
  const auto sections = codegen::filters::butterworth_sections(filter.order, filter.cutoff_hz, filter.rate_hz);
  // Pad with three time constants of the cut-off (at least the order), bounded by the record.
  const auto n = static_cast<long>(x.size());
  long pad = static_cast<long>(std::ceil(3.0 * filter.rate_hz / filter.cutoff_hz)) + 3 * filter.order;
  pad = std::min(pad, n - 1);
  std::vector<double> ext;
  ext.reserve(static_cast<std::size_t>(n + 2 * pad));
  for (long i = pad; i >= 1; --i) ext.push_back(2.0 * x.front() - x[static_cast<std::size_t>(i)]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (long i = 1; i <= pad; ++i) ext.push_back(2.0 * x.back() - x[static_cast<std::size_t>(n - 1 - i)]);
  run_cascade(sections, ext);
  std::reverse(ext.begin(), ext.end());
  run_cascade(sections, ext);
  std::reverse(ext.begin(), ext.end());
  return std::vector<double>(ext.begin() + pad, ext.begin() + pad + n);
}

}  // namespace tauguard::identification
