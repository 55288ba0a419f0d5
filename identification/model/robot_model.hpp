// The robots identification can run on, seen through their generated double-precision
// models (<build>/generated/robots/<robot>/<robot>_model.hpp): the base regressor Y_b(q, qd, qdd),
// M(q), g(q), the base parameters' names and shipped values (the truth of simulated data),
// the joint limits and the shipped friction. A plain struct of values and function
// pointers, so that the estimation code is written once for every robot and dof.
#pragma once

#include <string>
#include <vector>

namespace tauguard::identification {

struct RobotModel {
  std::string name;
  int dof = 0;
  int base_parameters = 0;  // nb: columns of Y_b
  std::vector<std::string> base_names;
  std::vector<double> base_values;  // theta_b as shipped (the simulator's truth)
  std::vector<double> position_min, position_max, velocity_limit, acceleration_limit, torque_limit;
  std::vector<double> coulomb_positive, coulomb_negative, viscous;  // shipped friction

  // Y_b(q, qd, qdd), row-major dof x nb, written to out (dof * nb doubles).
  void (*base_regressor)(const double* q, const double* qd, const double* qdd, double* out) = nullptr;
  // M(q), row-major dof x dof.
  void (*mass_matrix)(const double* q, double* out) = nullptr;
  // g(q), dof entries.
  void (*gravity)(const double* q, double* out) = nullptr;
  // M(q) qdd + C(q, qd) qd + g(q).
  void (*inverse_dynamics)(const double* q, const double* qd, const double* qdd, double* out) = nullptr;
};

// The robots with a binding, comma separated, for messages.
std::string identification_robots();

// The binding of a robot by name; std::invalid_argument naming the robot and the known
// ones otherwise.
const RobotModel& robot_model(const std::string& name);

}  // namespace tauguard::identification
