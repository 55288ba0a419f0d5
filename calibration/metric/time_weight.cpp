#include "tauguard/calibration/metric/time_weight.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tauguard::calibration {
namespace {

std::string text(const TimeWeightInterval& w) {
  return std::to_string(w.t0) + " to " + std::to_string(w.t1) + " s";
}

}  // namespace

void TimeWeight::add(const TimeWeightInterval& w) {
  if (!std::isfinite(w.t0) || !std::isfinite(w.t1) || !std::isfinite(w.weight)) {
    throw std::invalid_argument("time weight: times and weight must be finite numbers");
  }
  if (!(w.t0 < w.t1)) throw std::invalid_argument("time weight: the start must be before the end (" + text(w) + ")");
  if (w.weight < 0) throw std::invalid_argument("time weight: the weight must be >= 0, got " + std::to_string(w.weight));
  for (const auto& o : intervals_) {
    if (w.t0 < o.t1 && o.t0 < w.t1) {
      throw std::invalid_argument("time weight: " + text(w) + " overlaps " + text(o));
    }
  }
  intervals_.push_back(w);
  std::sort(intervals_.begin(), intervals_.end(), [](const auto& a, const auto& b) { return a.t0 < b.t0; });
}

double TimeWeight::at(double t) const {
  for (const auto& w : intervals_) {
    if (t >= w.t0 && t < w.t1) return w.weight;
  }
  return 1.0;
}

std::vector<TimeWeight::Piece> TimeWeight::pieces(double ts, double tf) const {
  std::vector<double> cuts = {ts, tf};
  for (const auto& w : intervals_) {
    for (double c : {w.t0, w.t1}) {
      if (c > ts && c < tf) cuts.push_back(c);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<Piece> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    // The midpoint decides: the weight is constant on the open piece, whatever the ends say.
    out.push_back({cuts[i], cuts[i + 1], at(0.5 * (cuts[i] + cuts[i + 1]))});
  }
  return out;
}

}  // namespace tauguard::calibration
