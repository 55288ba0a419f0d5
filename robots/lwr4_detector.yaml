# The detector's default parameters for the KUKA LWR IV+ (robot 'lwr4'), from the thesis's
# tables and the robot file; every value says where it comes from. A starting point to
# calibrate from (tauguard-calibrate fits beta, alpha, gamma, C and the velocity tables to a
# particular robot: docs/calibration.md), not a calibration. Format: docs/detector-file.md.
format: tauguard-detector-1
robot: lwr4
description: lwr4.yaml
model_band: lwr4_model_band.yaml
sources:
  - "Sotoudehnejad 2013 (thesis): Table 2.3 (link-side Coulomb friction), Table 4.2 (gamma), Table 5.7 (alpha, gamma, C, beta of joints 1-3), Chapter 5 (K_I = 20), section 3.6.2 (the model-based estimate from the joint torque sensors)"
  - "robots/lwr4.yaml: the motor-side friction (Table 2.2) and the joint limits behind the monitors"
sample_time_s: 0.001            # FRI at 1 kHz
state_estimate:                 # Chapter 3's 5th-order Butterworth; 20 Hz is our choice (the thesis gives no cutoff)
  velocity_filter: {butterworth_order: 5, cutoff_hz: 20}
  acceleration_filter: {butterworth_order: 5, cutoff_hz: 20}
torque_sensors: true            # the LWR measures the joint torque of every joint
observer_gain: [20, 20, 20, 20, 20, 20, 20]   # K_I of Chapter 5, 1/s
motor_friction: {from: description, coulomb_deadband_rad_s: 0.01}   # Table 2.2 via robots/lwr4.yaml
link_friction:                  # Table 2.3: tau_fr,L = C_L sgn(qd)
  coulomb: [0.9661, 0.4561, 0.9952, 0.8136, 0.2805, 0.1313, 0.1865]
  coulomb_deadband_rad_s: 0.01
model_based_torque: sensor      # section 3.6.2: the motor torque would add the rotor inertia and the motor-side friction to the estimate's error
decision: {combination: any}
monitors: {position_margin_rad: 0.035, torque_factor: 1.5, stale_cycles: 2}
enabled:
  constant: [1, 2, 3, 4, 5, 6, 7]
  time_variant: [1, 2, 3]       # the LWR variant (eq. 5.39) with Table 5.7
# Per joint: constant beta from Table 5.7 for joints 1-3, ASSUMED 2.5 N m for joints 4-7
# (which the thesis's experiments kept at rest), the same on r_s; the velocity family's gamma
# = gamma_s from Table 4.2 (its tables, Fig. 4.4, are not given as numbers: the family stays
# disabled until calibrated); the model-based constant ASSUMED 0.5 N m (|tau_L err| +
# |tau_fr err| + B_d; the family is disabled by default: its band is the most expensive part
# of a step).
joints:
  - joint: 1
    constant: {beta: 2.5662}
    constant_sensor: {beta: 2.5662}
    model_based: {constant: 0.5}
    velocity: {gamma: 0.002}
    velocity_sensor: {gamma: 0.002}
    time_variant: {variant: lwr, alpha: 2.0137, gamma: 0.0020, C: 0.2678}
  - joint: 2
    constant: {beta: 2.4758}
    constant_sensor: {beta: 2.4758}
    model_based: {constant: 0.5}
    velocity: {gamma: 5.06e-4}
    velocity_sensor: {gamma: 5.06e-4}
    time_variant: {variant: lwr, alpha: 1.8727, gamma: 5.0523e-4, C: 0.5654}
  - joint: 3
    constant: {beta: 2.8413}
    constant_sensor: {beta: 2.8413}
    model_based: {constant: 0.5}
    velocity: {gamma: 0.005}
    velocity_sensor: {gamma: 0.005}
    time_variant: {variant: lwr, alpha: 2.3715, gamma: 0.0521, C: 0.4367}
  - joint: 4
    constant: {beta: 2.5}
    constant_sensor: {beta: 2.5}
    model_based: {constant: 0.5}
    velocity: {gamma: 0.001}
    velocity_sensor: {gamma: 0.001}
  - joint: 5
    constant: {beta: 2.5}
    constant_sensor: {beta: 2.5}
    model_based: {constant: 0.5}
    velocity: {gamma: -0.0054}
    velocity_sensor: {gamma: -0.0054}
  - joint: 6
    constant: {beta: 2.5}
    constant_sensor: {beta: 2.5}
    model_based: {constant: 0.5}
    velocity: {gamma: 0.0188}
    velocity_sensor: {gamma: 0.0188}
  - joint: 7
    constant: {beta: 2.5}
    constant_sensor: {beta: 2.5}
    model_based: {constant: 0.5}
    velocity: {gamma: -0.0592}
    velocity_sensor: {gamma: -0.0592}
