# The detector for the Franka Emika Panda (robot 'panda', robots/panda.yaml: Gaz et al.
# 2019's feasible parameters and sigmoid friction). A starting point to calibrate from, not
# a calibration: Gaz et al. identify the model, not a detector. Format: docs/detector-file.md.
#   sample_time_s: libfranka's 1 kHz control loop (Franka Control Interface documentation).
#   torque_sensors: true: every joint measures its link-side torque tau_J.
#   link_friction: the description's sigmoid, identified by Gaz et al. from those link-side
#     torques, so it is the torque-sensor observer's friction (eq. 4.9).
#   motor_friction: the same sigmoid, ASSUMED: on a Panda the "motor" torque of the r
#     observer is the commanded joint torque, whose friction nobody publishes.
#   observer_gain: K_I = 20 (the thesis's Chapter 5 value), ASSUMED for this arm.
#   constant beta: ASSUMED 3 N m on joints 1-4 and 1 N m on joints 5-7 (3.4 % and 8 % of
#     the 87 and 12 N m torque limits), the same on r_s.
#   model-based constant: ASSUMED 1 N m (the family is disabled by default).
format: tauguard-detector-1
robot: panda
description: panda.yaml
model_band: panda_model_band.yaml
sources:
  - "Gaz et al., IEEE RA-L 4(4) 2019, via robots/panda.yaml: the model and the sigmoid friction"
  - "Franka Control Interface documentation: the 1 kHz control loop, the link-side joint torque sensors"
  - "Sotoudehnejad 2013 (thesis): K_I = 20 (Chapter 5); every threshold here is ASSUMED"
sample_time_s: 0.001
state_estimate:
  velocity_filter: {butterworth_order: 5, cutoff_hz: 20}
  acceleration_filter: {butterworth_order: 5, cutoff_hz: 20}
torque_sensors: true
observer_gain: [20, 20, 20, 20, 20, 20, 20]
motor_friction: {from: description, coulomb_deadband_rad_s: 0.01}
link_friction: {from: description}
model_based_torque: sensor
decision: {combination: any}
monitors: {position_margin_rad: 0.035, torque_factor: 1.5, stale_cycles: 2}
enabled:
  constant: [1, 2, 3, 4, 5, 6, 7]
  constant_sensor: [1, 2, 3, 4, 5, 6, 7]
joints:
  - {joint: 1, constant: {beta: 3}, constant_sensor: {beta: 3}, model_based: {constant: 1}}
  - {joint: 2, constant: {beta: 3}, constant_sensor: {beta: 3}, model_based: {constant: 1}}
  - {joint: 3, constant: {beta: 3}, constant_sensor: {beta: 3}, model_based: {constant: 1}}
  - {joint: 4, constant: {beta: 3}, constant_sensor: {beta: 3}, model_based: {constant: 1}}
  - {joint: 5, constant: {beta: 1}, constant_sensor: {beta: 1}, model_based: {constant: 1}}
  - {joint: 6, constant: {beta: 1}, constant_sensor: {beta: 1}, model_based: {constant: 1}}
  - {joint: 7, constant: {beta: 1}, constant_sensor: {beta: 1}, model_based: {constant: 1}}
