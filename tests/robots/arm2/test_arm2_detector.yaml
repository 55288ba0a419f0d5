# The test arm's detector (docs/detector-file.md): 1 kHz, torque sensors, the constant
# thresholds on r and r_s on both joints; the numbers are starting points that
# tauguard-calibrate replaces in the test.
format: tauguard-detector-1
robot: test_arm2
description: test_arm2.yaml
model_band: test_arm2_model_band.yaml
sources:
  - "made-up test values"
sample_time_s: 0.001
state_estimate:
  velocity_filter: {butterworth_order: 5, cutoff_hz: 20}
  acceleration_filter: {butterworth_order: 5, cutoff_hz: 20}
torque_sensors: true
observer_gain: [20, 20]
motor_friction: {from: description, coulomb_deadband_rad_s: 0.01}
link_friction: {coulomb: [0.1, 0.05], coulomb_deadband_rad_s: 0.01}
model_based_torque: sensor
decision: {combination: any}
monitors: {position_margin_rad: 0.035, torque_factor: 1.5, stale_cycles: 2}
enabled:
  constant: [1, 2]
  constant_sensor: [1, 2]
joints:
  - joint: 1
    constant: {beta: 3.0}
    constant_sensor: {beta: 1.5}
    model_based: {constant: 0.5}
  - joint: 2
    constant: {beta: 2.0}
    constant_sensor: {beta: 1.0}
    model_based: {constant: 0.5}
