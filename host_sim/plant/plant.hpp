// The simulated robot: true rigid-body dynamics, friction, optional joint elasticity and
// the sensors, integrated with classical RK4 at a fixed sub-step under a zero-order-hold
// motor command. Model (thesis eq. 2.1, link-side units):
//
//   rigid (default, theta = q; the description's rotor inertia Ia and friction tau_fr sit
//   on the motor side of the torque sensor):
//     (M(q) + Ia) qdd + c + g + tau_fL(qd) = tau_m - tau_fr(qd, z) + tau_ext
//     tau_J = tau_m - Ia qdd - tau_fr          (what the torque sensor measures)
//   flexible (PlantOptions::flexible set; the motor inertia B replaces Ia):
//     B theta_dd + tau_J + tau_fr(theta_d, z) = tau_m
//     M(q) qdd + c + g + tau_fL(qd)           = tau_J + tau_ext
//     tau_J = K (theta - q) + D (theta_d - qd)
//   the torque sensor reads that whole tau_J (the thesis's tau_L of eq. 2.1c), or with
//   FlexibleJoints::sensor = kSpring only the spring K (theta - q) (the thesis's tau_J, so
//   that tau_L = tau_J + D K^-1 d/dt tau_J and eq. 2.12's elasticity term is in the data).
//
// tau_fL is an optional extra link-side Coulomb friction (PlantOptions::link_coulomb).
#pragma once

#include <optional>

#include "tauguard/formats/common/vectors.hpp"
#include "tauguard/host_sim/plant/friction.hpp"
#include "tauguard/host_sim/plant/rigid_body.hpp"
#include "tauguard/host_sim/plant/sensors.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::sim {

// External joint torques (contacts). Evaluated at every RK4 stage with the stage's time
// and state, so spring-damper contacts see the state they act on. It must be a function of
// (t, q, qd) only: Plant::step calls it 4 * substeps + 1 times per control period.
struct ExternalTorque {
  virtual ~ExternalTorque() = default;
  virtual Vec joint_torque(double t, const Vec& q, const Vec& qd) = 0;
};

struct FlexibleJoints {
  Vec stiffness;      // K per joint, N m/rad, > 0
  Vec damping;        // D per joint, N m s/rad, >= 0
  Vec motor_inertia;  // B per joint (link side), kg m^2, > 0; replaces the description's Ia
  // What the joint torque sensor measures: the spring and the damper (the torque that
  // drives the link), or the spring alone (eq. 2.1's tau_J).
  enum class Sensor { kSpringAndDamper, kSpring };
  Sensor sensor = Sensor::kSpringAndDamper;
};

struct SensorOptions {
  EncoderOptions encoder;
  TorqueSensorOptions torque_sensor;
  MotorOptions motor;
};

// The default sub-step count: 10 per control period (0.1 ms for the LWR at 1 ms, 0.3 ms
// for the PUMA at 3 ms). Stability at these steps, which decided the number:
//  * PUMA LuGre joints: the bristle relaxation rate sigma0 |qd| / s(qd) reaches
//    1e4 * 3 / 6.36 = 4.7e3 1/s at the 3 rad/s velocity limit (joint 3); RK4 is stable for
//    real eigenvalues down to -2.79 / h, i.e. h < 0.59 ms. 0.3 ms leaves a factor 2.
//  * Coulomb tanh slope C / v_eps on the joint's effective inertia 1 / (M^-1)_ii: the
//    Plant raises v_eps per joint to C (M^-1)_ii h (rate h * slope / inertia <= 1, see
//    plant.cpp) so that any sub-step is stable.
//  * energy drift of the free (frictionless) swing: see README.md (measured values).
// The constructor checks these modes (and the flexible joints' springs) against RK4's
// stability limits and throws std::invalid_argument naming the substeps that would do.
inline constexpr int kDefaultSubsteps = 10;

struct PlantOptions {
  double control_period_s = 1e-3;
  int substeps = kDefaultSubsteps;  // RK4 steps per control period, >= 1
  FrictionOptions friction;
  SensorOptions sensors;
  std::optional<FlexibleJoints> flexible;  // unset: rigid joints (theta = q)
  // Extra link-side Coulomb friction level per joint (symmetric, N m, >= 0, regularised
  // like the motor-side Coulomb); empty = none. Not seen by the torque sensor's reading
  // as friction: it acts between the sensor and the link.
  Vec link_coulomb;
};

struct Measurement {
  double t = 0;
  Vec q_encoder;                     // link position, quantised
  Vec tau_m;                         // delivered motor torque as measured (with current noise)
  std::optional<Vec> tau_s;          // torque sensor reading; unset if the sensor is off
  std::optional<Vec> theta_encoder;  // motor position (link side, quantised); flexible only
};

class Plant {
 public:
  Plant(const robot::RobotDescription& truth, PlantOptions options);

  // Restart at t = 0 in state (q0, qd0): LuGre bristles relaxed (z = 0), motor at the link
  // (theta = q0, theta_d = qd0, i.e. springs unloaded), sensor hysteresis and noise
  // sequences restarted. The delivered torque is 0 until the first step, and measure()
  // already holds the reading of that state.
  void reset(const Vec& q0, const Vec& qd0);

  // One control period: tau_command held (after clipping), `substeps` RK4 steps.
  void step(const Vec& tau_command, ExternalTorque* ext);

  int dof() const { return model_.dof(); }
  const PlantOptions& options() const { return options_; }
  double time() const { return t_; }
  double substep_s() const { return h_; }
  const Vec& q() const { return q_; }
  const Vec& qd() const { return qd_; }
  const Vec& qdd() const { return qdd_; }          // at the end of the last step
  const Vec& tau_J() const { return tau_J_; }      // true joint torque on the link side, end of step
  const Vec& tau_m() const { return tau_m_; }      // delivered motor torque held in the last step
  const Vec& lugre_z() const { return z_; }        // bristle states (0 for non-LuGre joints)
  const Vec& theta() const { return theta_; }      // motor position (= q when rigid)
  const Vec& theta_d() const { return theta_d_; }
  // Ground truth of the contacts: external joint torque at the end of the last step, and
  // its mean over the last control period (RK4-weighted quadrature of the stage values).
  const Vec& tau_ext_end() const { return tau_ext_end_; }
  const Vec& tau_ext_mean() const { return tau_ext_mean_; }
  // What the controller/detector sees, sampled once at the end of each step (and at reset).
  const Measurement& measure() const { return measurement_; }

  // The true dynamics (with the description's rotor inertia in the rigid case, without in
  // the flexible case) and friction, e.g. for energies and contact kinematics.
  const RigidBody& model() const { return model_; }
  const JointFriction& friction() const { return friction_; }
  // Total mechanical energy of the current state: kinetic + potential (+ spring and motor
  // kinetic energy when flexible).
  double energy() const;

 private:
  struct State {
    Vec q, qd, z, theta, theta_d;
  };
  struct Derivative {
    Vec qd, qdd, zdot, theta_d, theta_dd;
  };
  struct Outputs {
    Vec tau_J, tau_sensed, tau_ext, qdd;
  };
  void derivative(double t, const State& s, ExternalTorque* ext, Derivative& d, Outputs& out) const;
  void sample_measurement();
  void check_state(const Vec& v, const char* name) const;
  void check_stability(const robot::RobotDescription& truth, const Vec& minv) const;

  static RigidBody make_model(const robot::RobotDescription& truth, const PlantOptions& o);

  PlantOptions options_;
  RigidBody model_;
  JointFriction friction_;
  MotorDrive motor_;
  TorqueSensor torque_sensor_;
  Vec rotor_inertia_;   // rigid: the description's Ia (motor side of the sensor); flexible: 0
  Vec link_coulomb_, K_, D_, B_;
  bool flexible_ = false;
  double h_ = 0;

  double t_ = 0;
  Vec q_, qd_, qdd_, z_, theta_, theta_d_, tau_J_, tau_m_, tau_ext_end_, tau_ext_mean_;
  Vec tau_sensed_;  // what the torque sensor sees: tau_J_, or the spring alone (FlexibleJoints::sensor)
  Measurement measurement_;
};

}  // namespace tauguard::sim
