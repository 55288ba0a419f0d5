# The example arm's detector (docs/detector-file.md): 1 kHz, no joint torque sensors (the
# motor currents only), the constant threshold on r on every joint; the betas are starting
# points a calibration (tauguard-calibrate) would replace.
format: tauguard-detector-1
robot: arm3
description: arm3.yaml
model_band: arm3_model_band.yaml
sources:
  - "made-up example values"
sample_time_s: 0.001
state_estimate:
  velocity_filter: {butterworth_order: 5, cutoff_hz: 20}
  acceleration_filter: {butterworth_order: 5, cutoff_hz: 20}
torque_sensors: false
observer_gain: [20, 20, 20]
motor_friction: {from: description, coulomb_deadband_rad_s: 0.01}
model_based_torque: motor
decision: {combination: any}
monitors: {position_margin_rad: 0.035, torque_factor: 1.5, stale_cycles: 2}
enabled:
  constant: [1, 2, 3]
joints:
  - joint: 1
    constant: {beta: 4.0}
    model_based: {constant: 1.0}
  - joint: 2
    constant: {beta: 4.0}
    model_based: {constant: 1.0}
  - joint: 3
    constant: {beta: 2.0}
    model_based: {constant: 0.5}
