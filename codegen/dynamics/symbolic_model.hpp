// The rigid-body model of a robot description as expression graphs: forward kinematics,
// link Jacobians, and the recursive Newton-Euler algorithm in two forms, with the
// description's numbers (the model functions) and with the inertial parameters left as
// regressor columns (tau = Y(q, qd, qdd) theta).
//
// Input numbering in every graph: q_i is input i (it enters only through sin/cos of input
// i), qd_i is input n+i, qdd_i is input 2n+i.
#pragma once

#include <vector>

#include "tauguard/codegen/dynamics/vec3.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::dynamics {

// The joint-rate inputs of one Newton-Euler pass; they may be inputs, constants or other
// expressions (for example qdd := qd gives M(q) qd).
struct Motion {
  std::vector<Ex> qd;
  std::vector<Ex> qdd;
  bool with_gravity = true;
};

class SymbolicModel {
 public:
  SymbolicModel(Graph& g, const robot::RobotDescription& robot);

  int dof() const { return n_; }
  Graph& graph() { return g_; }
  const robot::RobotDescription& robot() const { return robot_; }

  int q_var(int i) const { return i; }
  int qd_var(int i) const { return n_ + i; }
  int qdd_var(int i) const { return 2 * n_ + i; }
  int input_count() const { return 3 * n_; }

  Motion inputs() const;                       // qd, qdd as inputs, with gravity
  Motion zero_motion(bool with_gravity) const;  // all rates zero

  // Pose of link frame i in the base frame.
  struct Pose {
    M3 R;
    V3 p;
  };
  std::vector<Pose> forward_kinematics();
  // Geometric Jacobian (6 x n, rows [v; w] in base coordinates) of link frame i's origin.
  std::vector<std::array<Ex, 6>> link_jacobian_columns(int link);

  // Joint torques of the rigid body model with the description's parameters (known zeros
  // applied), including rotor inertia Ia_i * qdd_i.
  std::vector<Ex> newton_euler(const Motion& m);
  // Regressor columns for the classical parameters `columns` (indices link*11 + param):
  // result[c][i] is dtau_i / dtheta_columns[c].
  std::vector<std::vector<Ex>> regressor(const Motion& m, const std::vector<int>& columns);

  // Coefficients of the classical parameters `columns` in T (T = sum_c T_c theta_c).
  std::vector<Ex> kinetic_energy_regressor(const std::vector<int>& columns);
  // Y_C'(q, qd): C(q, qd)' qd = Y_C' theta, one column per entry of `columns`, row-major.
  std::vector<Ex> coriolis_transpose_regressor(const std::vector<int>& columns);
  std::vector<Ex> momentum();                 // p = M(q) qd
  Ex kinetic_energy();                        // T = qd' M(q) qd / 2, from the link velocities
  std::vector<Ex> gravity();                  // g(q)
  std::vector<Ex> mass_matrix();              // row-major n x n
  std::vector<Ex> coriolis_transpose_qd();    // C(q, qd)' qd = dT/dq, by reverse mode on T
  std::vector<Ex> coriolis_matrix();          // Christoffel C(q, qd), row-major n x n
  std::vector<Ex> inverse_dynamics();         // tau(q, qd, qdd)

 private:
  struct LinkKinematics {
    M3 R;       // parent frame -> this frame rotation
    V3 p;       // this frame's origin in the parent frame
    V3 w, wd;   // angular velocity and acceleration, own coordinates
    V3 a;       // origin acceleration (gravity as -g), own coordinates
  };
  M3 joint_rotation(int i);
  // Link origin velocity and angular velocity in link coordinates, for the kinetic energy.
  void link_velocities(std::vector<V3>& v, std::vector<V3>& w);
  std::vector<LinkKinematics> kinematics(const Motion& m);

  Graph& g_;
  const robot::RobotDescription& robot_;
  int n_;
  std::vector<V3> axis_body_;  // joint axis in link coordinates
  std::vector<V3> r_body_;     // joint point -> link origin, link coordinates
};

}  // namespace tauguard::dynamics
