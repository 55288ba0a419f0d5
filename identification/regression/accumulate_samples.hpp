// Samples into the stacked regression: one block of dof equations per sample, after a check
// that every value is finite (a NaN would silently poison the triangle and every estimate
// after it). A joint's equation is left out while the joint is slower than min_speed: its
// Coulomb friction steps there, and the low-pass that the torques went through has smeared
// the step over some tens of milliseconds, so those torques do not follow any friction
// model of the velocity (each row is an equation of its own, so leaving one out biases
// nothing).
#pragma once

#include "tauguard/identification/data/log_samples.hpp"
#include "tauguard/identification/regression/column_layout.hpp"
#include "tauguard/identification/regression/regression_accumulator.hpp"

namespace tauguard::identification {

// Throws DataError naming the source, the sample's time, the quantity, the joint and the
// value of the first non-finite entry.
struct RowSelection {
  double min_speed = 0.1;  // rad/s
};

// Returns the number of equations added.
long accumulate_samples(const RobotModel& robot, const ColumnLayout& layout, const Samples& samples,
                        RegressionAccumulator& into, const RowSelection& selection = {});

}  // namespace tauguard::identification
