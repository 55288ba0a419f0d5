// The results of a scored run as tables in the style of the thesis's Tables 3.3, 4.3, 5.4
// and 5.9: one summary row per threshold family, one row per collision; as Markdown (to
// read) and CSV (to process).
#pragma once

#include <string>

#include "tauguard/host_sim/scene/score.hpp"

namespace tauguard::sim {

struct ReportHeader {
  std::string scene;        // scene name
  std::string scene_file;   // path it was read from
  std::string robot;
  unsigned long long seed = 0;
  std::string arithmetic;   // "fixed" or "double"
  double tool_kg = 0;       // the mass of the tool the robot holds (the scene's `tool`), 0: none
};

// "fixed-point detector" or "double-precision detector" for a header's arithmetic.
std::string detector_label(const ReportHeader& h);

std::string results_markdown(const ReportHeader& header, const ScoreResult& score);
std::string summary_csv(const ScoreResult& score);
std::string events_csv(const ScoreResult& score);

}  // namespace tauguard::sim
