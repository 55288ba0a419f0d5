// The unknowns of the stacked regression (eq. 2.13): the robot's nb base parameters, then
// per joint the friction columns chosen (Coulomb C+ and C- as separate columns, selected by
// the sign of the joint velocity as in Tables 2.2 and 2.3, and viscous), in the order
// base..., then for joint 1: C+1, C-1, Fv1, joint 2: ...; and with the joint-elasticity
// term of eq. 2.12 (torque-sensor data of flexible joints), one column per joint last:
// DK1..DKn, the unknown D_j / K_j (s) times -d/dt tau_J,j, since
//   Y_b theta_b - D K^-1 d/dt tau_J + tau_fr,L = tau_J        (eq. 2.12, 2.13).
#pragma once

#include <string>
#include <vector>

#include "tauguard/identification/model/robot_model.hpp"

namespace tauguard::identification {

struct FrictionColumns {
  bool coulomb = true;           // C+ and C- per joint
  bool viscous = true;           // Fv per joint
  double velocity_deadband = 1e-3;  // rad/s: |qd| at or below this selects neither Coulomb column
};

struct ColumnLayout {
  int dof = 0;
  int base = 0;  // nb
  FrictionColumns friction;
  bool elasticity = false;         // the DKj columns of eq. 2.12
  std::vector<std::string> names;  // every column, in order

  int columns() const { return static_cast<int>(names.size()); }
  // Column of joint j's C+, C-, Fv, or -1 when that kind is not in the layout.
  int coulomb_positive_column(int j) const;
  int coulomb_negative_column(int j) const;
  int viscous_column(int j) const;
  // Column of joint j's D_j / K_j, or -1 without the elasticity term.
  int elasticity_column(int j) const;
  // The joint of a friction or elasticity column (to name the contributing joint).
  int friction_joint(int column) const;  // -1 for a base parameter
};

ColumnLayout make_layout(const RobotModel& robot, const FrictionColumns& friction, bool elasticity = false);

// The dof rows of the stacked regressor for one sample, row-major dof x columns():
// [Y_b(q, qd, qdd) | friction | -diag(tau_dot)], written to out. tau_dot (d/dt of the
// measured joint torque) is needed only when the layout has the elasticity columns.
void regressor_rows(const RobotModel& robot, const ColumnLayout& layout, const double* q, const double* qd,
                    const double* qdd, double* out, const double* tau_dot = nullptr);

// The true parameter vector of a layout: the robot's shipped base parameters and friction
// (C+ = kCoulombPositive, C- = kCoulombNegative, Fv = kViscous), and 0 for D_j / K_j (a
// rigid robot). For simulated data.
std::vector<double> shipped_parameters(const RobotModel& robot, const ColumnLayout& layout);

}  // namespace tauguard::identification
