// Identification from a controller's mass matrix and gravity vector (Section 2.3.2, eq.
// 2.14, 2.15): the LWR's FRI gives M(q) and g(q) as the controller computes them, which are
// linear in the same base parameters, g(q) = Y_g(q) theta_b with Y_g(q) = Y_b(q, 0, 0), and
// column i of M, M(q) e_i = Y_Mi(q) theta_b with Y_Mi(q) = Y_b(q, 0, e_i) - Y_g(q). Stacking
// g and every column of M over the recorded q gives a regression on theta_b alone, free of
// friction and of the noise of differentiated q. The accumulator's "joints" are the terms
// here: 0..n-1 the Y_Mi, n the Y_g, so that the report names the contributing terms.
#pragma once

#include <string>
#include <vector>

#include "tauguard/identification/model/robot_model.hpp"
#include "tauguard/identification/regression/regression_accumulator.hpp"

namespace tauguard::identification {

struct MassGravitySample {
  std::vector<double> q;  // dof
  std::vector<double> m;  // dof x dof row-major, as the controller reports it
  std::vector<double> g;  // dof
};

// A fresh accumulator for the robot: nb columns, dof + 1 terms.
RegressionAccumulator mass_gravity_accumulator(const RobotModel& robot);

// Adds the n(n + 1) equations of one sample (all n columns of M and g; the symmetric
// half of M repeats information but weighs every entry as the controller gave it).
void add_mass_gravity_sample(const RobotModel& robot, const MassGravitySample& sample, RegressionAccumulator& into);

// "Y_M1,2,3, Y_g" per column, from the accumulator's term energies.
std::vector<std::string> contributing_terms(const Eigen::MatrixXd& term_energy, double share = 1e-9);

}  // namespace tauguard::identification
