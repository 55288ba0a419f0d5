// Plots (PNG) of a run in the style of the thesis's Figures 3.4, 4.6 and 5.13: for each
// enabled threshold family, one panel per joint it watches with the residual, the band's
// edges, the true external joint torque and the true contact intervals shaded. Drawn by
// gnuplot (Debian package gnuplot-nox, pngcairo terminal) from a data file and a script
// written beside the PNGs, so a reader can rerun or restyle them.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "tauguard/host_sim/scene/score.hpp"
#include "tauguard/host_sim/scene/trace.hpp"

namespace tauguard::sim {

struct PlotRequest {
  std::string out_dir;     // existing directory
  std::string scene;       // used in file names and titles
  // joints_per_family[f][j]: family f is enabled on joint j (only those are drawn).
  std::array<std::array<bool, 8>, detector::kNumFamilies> joints_per_family{};
};

// Writes <out_dir>/<scene>_trace.dat, <scene>_plots.gp and one <scene>_<family>.png per
// enabled family; returns the PNG paths. Throws std::runtime_error naming the command when
// gnuplot is missing or fails.
std::vector<std::string> write_plots(const PlotRequest& request, const Trace& trace, const ScoreResult& score);

}  // namespace tauguard::sim
