#include "tauguard/identification/estimation/elimination.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tauguard::identification {

bool insignificant(double t, double weight_percent, const EliminationOptions& options) {
  return std::abs(t) < options.t_threshold && weight_percent < options.weight_threshold_percent;
}

EliminationResult eliminate(RegressionAccumulator& data, const std::vector<int>& columns,
                            const std::vector<std::string>& all_names, const EliminationOptions& options) {
  const int p = data.columns();
  EliminationResult r;
  r.final_estimate = Eigen::VectorXd::Zero(p);
  r.final_standard_error = Eigen::VectorXd::Zero(p);
  r.significant.assign(static_cast<std::size_t>(p), false);
  r.eliminated_in.assign(static_cast<std::size_t>(p), 0);
  std::vector<int> current = columns;
  for (int iteration = 1;; ++iteration) {
    if (iteration > options.max_iterations) {
      throw std::runtime_error("elimination did not settle within " + std::to_string(options.max_iterations) + " iterations");
    }
    r.iterations.push_back(fit_least_squares(data, current, all_names, options.identifiability));
    const LeastSquaresFit& f = r.iterations.back();
    std::vector<int> next;
    for (std::size_t i = 0; i < current.size(); ++i) {
      const int c = current[i];
      const auto e = static_cast<Eigen::Index>(i);
      const bool kept = std::find(options.keep.begin(), options.keep.end(), c) != options.keep.end();
      if (!kept && insignificant(f.t_statistic[e], f.weights.percent[e], options)) {
        r.eliminated_in[static_cast<std::size_t>(c)] = iteration;
      } else {
        next.push_back(c);
      }
    }
    if (next.size() == current.size()) break;
    if (next.empty()) throw std::runtime_error("elimination removed every parameter: the thresholds are too high for these data");
    current = std::move(next);
  }
  const LeastSquaresFit& last = r.iterations.back();
  for (std::size_t i = 0; i < last.columns.size(); ++i) {
    const int c = last.columns[i];
    r.final_estimate[c] = last.estimate[static_cast<Eigen::Index>(i)];
    r.final_standard_error[c] = last.standard_error[static_cast<Eigen::Index>(i)];
    r.significant[static_cast<std::size_t>(c)] = true;
  }
  return r;
}

}  // namespace tauguard::identification
