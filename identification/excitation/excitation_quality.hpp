// How well a trajectory excites the stacked regression: its references (q, qd, qdd)
// sampled every dt, the regressor [Y_b | friction] stacked, and the condition number of the
// column-scaled regressor (the measure Swevers et al., the thesis's ref. [7], optimise;
// column scaling so that units do not count). Infinite when some parameter is not excited.
#pragma once

#include "tauguard/identification/model/robot_model.hpp"
#include "tauguard/formats/trajectory/trajectory.hpp"
#include "tauguard/identification/regression/column_layout.hpp"

namespace tauguard::identification {

struct ExcitationQuality {
  double condition_number = 0;
  int rank = 0;
  int columns = 0;
};

ExcitationQuality excitation_quality(const RobotModel& robot, const ColumnLayout& layout,
                                     const sim::Trajectory& trajectory, double dt);

}  // namespace tauguard::identification
