#include "tauguard/identification/excitation/excitation_quality.hpp"

#include <numeric>
#include <stdexcept>
#include <vector>

#include "tauguard/identification/estimation/identifiability.hpp"
#include "tauguard/identification/regression/regression_accumulator.hpp"

namespace tauguard::identification {

ExcitationQuality excitation_quality(const RobotModel& robot, const ColumnLayout& layout,
                                     const sim::Trajectory& trajectory, double dt) {
  if (!(dt > 0)) throw std::invalid_argument("excitation: sample time must be positive");
  if (trajectory.dof() != robot.dof) throw std::invalid_argument("excitation: trajectory and robot differ in joints");
  const int p = layout.columns(), n = robot.dof;
  RegressionAccumulator acc(p, n);
  std::vector<double> rows(static_cast<std::size_t>(n * p)), zero(static_cast<std::size_t>(n), 0.0);
  for (double t = 0; t <= trajectory.duration(); t += dt) {
    const sim::Reference r = trajectory.at(t);
    regressor_rows(robot, layout, r.q.data(), r.qd.data(), r.qdd.data(), rows.data());
    // The torques do not matter for the conditioning.
    acc.add_sample(rows.data(), zero.data());
  }
  const Identifiability d = check_identifiability(acc.triangle().leftCols(p), layout.names);
  return {d.condition_number, d.rank, p};
}

}  // namespace tauguard::identification
