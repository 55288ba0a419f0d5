// The time weight w_t: 1 outside the given intervals, pieces cut at their ends, and
// intervals that would give one time two weights rejected.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "tauguard/calibration/metric/time_weight.hpp"

using tauguard::calibration::TimeWeight;

TEST(TimeWeight, IsOneOutsideTheIntervalsAndTheirWeightInside) {
  TimeWeight w;
  EXPECT_EQ(w.at(3.0), 1.0);
  w.add({2, 4, 0.25});
  w.add({0.5, 1, 3});
  EXPECT_EQ(w.at(0.0), 1.0);
  EXPECT_EQ(w.at(0.5), 3.0);
  EXPECT_EQ(w.at(1.0), 1.0);
  EXPECT_EQ(w.at(3.9), 0.25);
  EXPECT_EQ(w.at(4.0), 1.0);
  ASSERT_EQ(w.intervals().size(), 2u);
  EXPECT_EQ(w.intervals()[0].t0, 0.5);  // kept in time order
}

TEST(TimeWeight, PiecesAreCutAtIntervalEndsInsideTheSpan) {
  TimeWeight w;
  w.add({2, 4, 0});
  w.add({-3, -1, 5});  // before the span: no cut, no effect
  w.add({6, 9, 2});    // crosses the span's end
  const auto p = w.pieces(0, 7);
  ASSERT_EQ(p.size(), 4u);
  const double expected[4][3] = {{0, 2, 1}, {2, 4, 0}, {4, 6, 1}, {6, 7, 2}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(p[i].t0, expected[i][0]) << i;
    EXPECT_EQ(p[i].t1, expected[i][1]) << i;
    EXPECT_EQ(p[i].weight, expected[i][2]) << i;
  }
  EXPECT_EQ(TimeWeight().pieces(0, 7).size(), 1u);
}

TEST(TimeWeight, BadOrOverlappingIntervalsAreRejected) {
  TimeWeight w;
  EXPECT_THROW(w.add({1, 1, 1}), std::invalid_argument);
  EXPECT_THROW(w.add({2, 1, 1}), std::invalid_argument);
  EXPECT_THROW(w.add({0, 1, -1}), std::invalid_argument);
  EXPECT_THROW(w.add({0, std::numeric_limits<double>::infinity(), 1}), std::invalid_argument);
  w.add({1, 2, 0});
  w.add({2, 3, 0});  // touching is not overlapping
  EXPECT_THROW(w.add({1.5, 2.5, 1}), std::invalid_argument);
  EXPECT_THROW(w.add({0, 10, 1}), std::invalid_argument);
}
