// The time weight w_t(t) of the estimation metric (thesis eq. 3.24, 3.25): 1 everywhere
// except on the intervals given, where it is their weight. Piecewise constant, so that the
// metric can be integrated piece by piece and a jump of w_t never falls inside a step.
#pragma once

#include <vector>

namespace tauguard::calibration {

struct TimeWeightInterval {
  double t0 = 0, t1 = 0;  // s, t0 < t1; the weight holds on [t0, t1)
  double weight = 1;      // >= 0
};

class TimeWeight {
 public:
  // Throws std::invalid_argument for t0 >= t1, non-finite values, a negative weight, or an
  // interval that overlaps one added before (a time with two weights would be ambiguous).
  void add(const TimeWeightInterval& interval);

  double at(double t) const;
  const std::vector<TimeWeightInterval>& intervals() const { return intervals_; }

  struct Piece {
    double t0, t1, weight;
  };
  // [ts, tf] cut at every interval end inside it, in time order: w_t is constant on each.
  std::vector<Piece> pieces(double ts, double tf) const;

 private:
  std::vector<TimeWeightInterval> intervals_;  // sorted by t0, disjoint
};

}  // namespace tauguard::calibration
