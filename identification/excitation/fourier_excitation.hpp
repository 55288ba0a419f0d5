// Excitation by finite Fourier series optimised for the condition number of the stacked
// regressor (Swevers, Ganseman, Tukel, De Schutter, Van Brussel, IEEE Transactions on
// Robotics and Automation 13(5), 1997; the thesis's reference [7]): host_sim's
// FourierTrajectory, one period of which is judged (it is periodic), with
//   - every moved joint centred in its position range and at rest at t = 0 (and after whole
//     periods), the free coefficients being those of harmonics 2..L;
//   - the limits enforced by construction: each joint's coefficients are scaled down to the
//     tightest of its position range less the margin, and the speed fraction of its
//     velocity and acceleration limits (peaks taken on a grid of 2000 points a period, then
//     half a percent kept in reserve for what the grid misses), so that the search is
//     over directions only and every trial is feasible;
//   - the log of the condition number of the column-scaled regressor [Y_b | C+ C- Fv]
//     minimised by NLopt's Subplex (derivative free) from a seeded random start.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tauguard/identification/excitation/excitation_quality.hpp"
#include "tauguard/formats/trajectory/fourier.hpp"
#include "tauguard/identification/model/robot_model.hpp"
#include "tauguard/identification/regression/column_layout.hpp"

namespace tauguard::identification {

struct FourierSearch {
  double base_frequency_hz = 0.1;  // the period 1/f is the trajectory judged
  int harmonics = 5;               // L >= 2
  int periods = 6;                 // of the file written: duration = periods / f
  std::vector<int> joints;         // 0-based; empty: all
  double margin_rad = 0.1745329251994330;  // 10 degrees off both ends of each range
  double speed_fraction = 0.5;     // of the velocity and acceleration limits
  double sample_dt = 0.05;         // s, for the conditioning
  int max_evaluations = 1500;
  std::uint64_t seed = 0;          // the random start
};

struct FourierSearchResult {
  sim::FourierOptions options;  // the best, with search.periods periods
  ExcitationQuality start, best;
  int evaluations = 0;
};

FourierSearchResult search_fourier_excitation(const RobotModel& robot, const ColumnLayout& layout, const FourierSearch& s);

// The trajectory file of the result (kind fourier).
std::string fourier_trajectory_file(const RobotModel& robot, const FourierSearch& s, const FourierSearchResult& r);

}  // namespace tauguard::identification
