// Excitation by random quintics between random set points (the thesis's motion; host_sim's
// RandomQuinticTrajectory, so that the file written plays identically in host_sim): of a
// number of seeds, the one whose trajectory gives the best-conditioned stacked regressor,
// and the tauguard-trajectory-1 text (kind random_quintic) that reproduces it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tauguard/identification/excitation/excitation_quality.hpp"
#include "tauguard/formats/trajectory/random_quintic.hpp"

namespace tauguard::identification {

struct QuinticSearch {
  std::uint64_t first_seed = 0;
  int candidates = 20;
  double duration_s = 60;
  std::vector<int> joints;        // 0-based; empty: all
  double margin_rad = 0.1745329251994330;  // 10 degrees off both ends of each range
  double speed_fraction = 0.5;
  double sample_dt = 0.05;        // s, for the conditioning
};

struct QuinticCandidate {
  std::uint64_t seed = 0;
  ExcitationQuality quality;
};

struct QuinticSearchResult {
  std::vector<QuinticCandidate> candidates;  // in seed order
  std::size_t best = 0;                      // index of the lowest condition number
  sim::RandomQuinticOptions options;         // of the best
};

// The robot's limits as host_sim takes them.
std::vector<robot::JointLimits> model_limits(const RobotModel& robot);

QuinticSearchResult search_quintic_excitation(const RobotModel& robot, const ColumnLayout& layout, const QuinticSearch& s);

// The trajectory file of the best candidate.
std::string quintic_trajectory_file(const RobotModel& robot, const QuinticSearchResult& r);

}  // namespace tauguard::identification
