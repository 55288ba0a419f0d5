// Everything the detector is told about its robot besides the generated model: sample
// time, observer gains, filters, friction models, the parameters of every threshold family,
// the decision rule and the monitors' limits, in SI units as doubles.
//
// This is plain data. config.hpp turns it into the detector's own number format
// (quantize<Arith>); for the MCU that happens at compile time (an inline constexpr
// Config), so no floating point reaches the fixed-point build. Defaults for the shipped
// robots, with their sources, are their detector files (robots/<robot>_detector.yaml).
#pragma once

#include <cstdint>

#include "detector/families.hpp"
#include "detector/sos_filter_design.hpp"

namespace tauguard::detector {

inline constexpr int kMaxVelocityBins = 129;  // 0.06 rad/s bins: +-3.84 rad/s
inline constexpr int kLugreTableSize = 33;

enum class FrictionKind : std::uint8_t { kNone = 0, kCoulombViscous, kLuGre, kSigmoid };

// One joint's friction model (eq. 2.7, 2.8 Coulomb with separate C+ and C-; viscous;
// LuGre eq. 5.4 to 5.5; Gaz et al.'s sigmoid).
struct FrictionParameters {
  FrictionKind kind = FrictionKind::kNone;
  double coulomb_plus = 0;   // N m, for qd > deadband
  double coulomb_minus = 0;  // N m (negative, as in the thesis's Table 2.2), for qd < -deadband
  double viscous = 0;        // N m s/rad
  double deadband = 1e-3;    // rad/s: |qd| <= deadband gives no Coulomb term (sgn(0) = 0)
  // LuGre: z' = qd - sigma0 |qd| z / s(qd), tau = sigma1 z' + sigma0 z + sigma2 qd,
  // s(qd) = Fc + (Fs - Fc) exp(-alpha |qd|).
  double sigma0 = 0;  // N m/rad (bristle stiffness)
  double sigma1 = 0;  // N m s/rad (bristle damping)
  double sigma2 = 0;  // N m s/rad (viscous)
  double fc = 0;      // N m (Coulomb level)
  double fs = 0;      // N m (stiction level)
  double alpha = 0;   // s/rad (Stribeck decay)
  // Sigmoid (Gaz et al., IEEE RA-L 2019; sigmoid.hpp, docs/detector.md, "Friction"):
  // tau = phi1 / (1 + exp(-phi2 (qd + phi3))) - phi1 / (1 + exp(-phi2 phi3)), zero at rest.
  double phi1 = 0;  // N m (>= 0)
  double phi2 = 0;  // s/rad (> 0, at least 16/2047 for the proven fixed-point bound; 0 leaves
                    // the joint without friction)
  double phi3 = 0;  // rad/s (|phi3| < 2048)
};

// Velocity-indexed tables (eq. 4.35 to 4.39): bin b holds the value for qd in
// [(b - bins/2 - 0.5) w, (b - bins/2 + 0.5) w); velocities beyond the table use its end bins.
struct VelocityTable {
  double model_error[kMaxVelocityBins] = {};  // tau_fme(qd) (motor) or tau_sfe(qd) (sensor), N m
  double lower[kMaxVelocityBins] = {};        // L(qd), N m
  double upper[kMaxVelocityBins] = {};        // U(qd), N m
};

// A tool or payload held at the flange, a property of the run rather than of the robot: a
// rigid body in the last link's frame. The detector adds its dynamics to the generated
// model's through the model's payload regressors (model_binding.hpp), so the robot is not
// generated again for it. mass = 0: none.
struct Payload {
  double mass = 0;             // kg, >= 0
  double com[3] = {};          // m, centre of mass in the last link's frame
  double inertia_com[6] = {};  // kg m^2 about the centre of mass, the last link's axes: xx xy xz yy yz zz
};
inline constexpr int kPayloadParameters = 10;  // XX XY XZ YY YZ ZZ MX MY MZ M

// The payload's rigid-body parameters about the last link's origin (parallel axes:
// I_O = I_c + m (c'c 1 - c c')), in the regressors' order.
constexpr void payload_parameters(const Payload& b, double (&pi)[kPayloadParameters]) {
  const double c2 = b.com[0] * b.com[0] + b.com[1] * b.com[1] + b.com[2] * b.com[2];
  const double m = b.mass;
  pi[0] = b.inertia_com[0] + m * (c2 - b.com[0] * b.com[0]);  // XX
  pi[1] = b.inertia_com[1] - m * b.com[0] * b.com[1];         // XY
  pi[2] = b.inertia_com[2] - m * b.com[0] * b.com[2];         // XZ
  pi[3] = b.inertia_com[3] + m * (c2 - b.com[1] * b.com[1]);  // YY
  pi[4] = b.inertia_com[4] - m * b.com[1] * b.com[2];         // YZ
  pi[5] = b.inertia_com[5] + m * (c2 - b.com[2] * b.com[2]);  // ZZ
  pi[6] = m * b.com[0];                                        // MX
  pi[7] = m * b.com[1];                                        // MY
  pi[8] = m * b.com[2];                                        // MZ
  pi[9] = m;                                                   // M
}

template <int N>
struct Parameters {
  double sample_time = 1e-3;  // s
  double observer_gain[N] = {};  // K_I per joint, 1/s

  // State estimate: qd from differentiated positions through velocity_filter (unless the
  // joint modules provide it), qdd from differentiated qd through acceleration_filter.
  SosDesign velocity_filter = {};
  SosDesign acceleration_filter = {};
  bool use_module_velocity = false;
  bool use_module_acceleration = false;

  bool has_torque_sensors = false;
  FrictionParameters motor_friction[N] = {};  // tau_fr of the motor-torque observer (4.4)
  FrictionParameters link_friction[N] = {};   // tau_fr,L of the torque-sensor observer (4.9)
  // The reflected rotor inertia I_r,j the generated M(q) holds on its diagonal (the
  // description's rotor_inertia, kg m^2; the detector header copies the model's
  // kRotorInertia). The motor-torque observer needs the link inertia plus the rotors (eq.
  // 4.4), the torque sensor measures behind the rotor: its observer (eq. 4.9) and the
  // eq. 3.16 estimate from the sensors use M - I_r, i.e. p - I_r qd and tau - I_r qdd.
  double rotor_inertia[N] = {};
  // The run's flange payload (none by default): scenes, logs and the programs set it.
  Payload payload = {};

  // Families: enabled per joint.
  bool enabled[kNumFamilies][N] = {};
  // Contact level per family: a band ratio in [0, 1) of the collision band around its
  // centre, reported every cycle but not latched; 0 disables it.
  double contact_ratio[kNumFamilies] = {};

  double constant_beta[N] = {};         // N m (eq. 5.32)
  double constant_sensor_beta[N] = {};  // N m

  // Model-based: B_c,j = model_band_j(q, qd, qdd) (generated, eq. 3.36 without the
  // constant terms) + band_constant_j = |tau_L err| + |tau_fr err| + B_d.
  double model_band_constant[N] = {};  // N m
  // The tau_L of eq. 3.16: the joint torque sensors with the link-side friction (as in the
  // thesis's Chapter 3 experiment on the LWR), instead of the motor torque with the
  // motor-side friction. Only with has_torque_sensors (quantize() ignores it otherwise).
  bool model_based_uses_sensor = false;

  double velocity_bin_width = 0.06;  // rad/s (thesis section 4.5.2)
  int velocity_bins = kMaxVelocityBins;  // odd, <= kMaxVelocityBins
  double velocity_gamma[N] = {};         // gamma (eq. 4.25)
  double velocity_sensor_gamma[N] = {};  // gamma_s (eq. 4.27)
  VelocityTable velocity_table[N] = {};
  VelocityTable velocity_sensor_table[N] = {};

  double tv_alpha[N] = {};   // alpha, N m (eq. 5.33)
  double tv_gamma[N] = {};   // gamma (eq. 5.29)
  double tv_eps_fr[N] = {};  // eps_fr (eq. 5.18)
  bool tv_lwr_variant[N] = {};  // eq. 5.39: the friction term is -C K_I/(s+K_I) sgn(qd)
  double tv_lwr_c[N] = {};      // C, N m

  Combination combination = Combination::kAny;
  Family named_family = Family::kTimeVariant;
  int k_of_n = 1;

  // Monitors.
  int stale_cycles = 2;  // a sample may repeat this many cycles before kFaultStaleInput
  double position_min[N] = {};  // rad, raw plausibility (with margin beyond the joint limits)
  double position_max[N] = {};
  double motor_torque_max[N] = {};   // N m, |tau_m| above is implausible
  double sensor_torque_max[N] = {};  // N m
  double velocity_max[N] = {};       // rad/s, |qd estimate| above is implausible
  double acceleration_max[N] = {};   // rad/s^2
};

}  // namespace tauguard::detector
