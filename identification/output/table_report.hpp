// The elimination printed in the layout of the thesis's Table 2.7: one line per parameter,
// then for every iteration the regression result, its t-statistic, its relative weight
// (percent of the explained variance) and the significance mark (1 kept, 0 eliminated
// there, - eliminated earlier), the contributing joints (those whose rows of the stacked
// regressor excite the parameter) and the final estimate with its standard error.
#pragma once

#include <string>
#include <vector>

#include "tauguard/identification/estimation/elimination.hpp"
#include "tauguard/identification/regression/regression_accumulator.hpp"

namespace tauguard::identification {

// "J1,2,3" for every column: the joints whose rows carry more than `share` of its energy
// (RegressionAccumulator::joint_energy()).
std::vector<std::string> contributing_joints(const Eigen::MatrixXd& joint_energy, double share = 1e-9);

// contributing: one label per column (contributing_joints(), or the Y_Mi / Y_g terms of the
// mass-matrix regression).
std::string table_report(const EliminationResult& result, const std::vector<std::string>& names,
                         const std::vector<std::string>& contributing, const EliminationOptions& options);

}  // namespace tauguard::identification
