# The detector for Universal Robots' UR5e (robot 'ur5e', robots/ur5e.urdf as published with
# robots/ur5e_urdf_overrides.yaml). A starting point to calibrate from, not a calibration:
# UR publishes no friction, no rotor inertia and no thresholds, so the residual r of the
# motor-torque observer carries all of the joints' friction until tauguard-calibrate fits
# the bands to the arm's own collision-free logs (docs/calibration.md). Format:
# docs/detector-file.md.
#   sample_time_s: the e-Series controller's 500 Hz cycle (Universal Robots, RTDE guide:
#     "the controller ... at 500 Hz" for e-Series).
#   torque_sensors: false: the UR5e estimates joint torque from the motor currents; it has
#     no joint torque sensors, so the r_s families stay off.
#   observer_gain: K_I = 20, the thesis's Chapter 5 value, ASSUMED for this arm.
#   constant beta: ASSUMED 10 N m on joints 1-3 and 3 N m on joints 4-6 (about 7 % and 11 %
#     of their 150 and 28 N m torque limits), wide enough for unmodelled friction.
#   model-based constant: ASSUMED 2 N m (the family is disabled by default).
format: tauguard-detector-1
robot: ur5e
description: ur5e.urdf
urdf_overrides: ur5e_urdf_overrides.yaml
model_band: ur5e_model_band.yaml
sources:
  - "Universal Robots ur_description (robots/ur5e.urdf cites the files and commits): kinematics, inertia, limits"
  - "Universal Robots RTDE guide: the e-Series 500 Hz control cycle"
  - "Sotoudehnejad 2013 (thesis): K_I = 20 (Chapter 5); every threshold here is ASSUMED"
sample_time_s: 0.002
state_estimate:
  velocity_filter: {butterworth_order: 5, cutoff_hz: 20}
  acceleration_filter: {butterworth_order: 5, cutoff_hz: 20}
torque_sensors: false
observer_gain: [20, 20, 20, 20, 20, 20]
motor_friction: {from: description, coulomb_deadband_rad_s: 0.01}
model_based_torque: motor
decision: {combination: any}
monitors: {position_margin_rad: 0.035, torque_factor: 1.5, stale_cycles: 2}
enabled:
  constant: [1, 2, 3, 4, 5, 6]
joints:
  - {joint: 1, constant: {beta: 10}, model_based: {constant: 2}}
  - {joint: 2, constant: {beta: 10}, model_based: {constant: 2}}
  - {joint: 3, constant: {beta: 10}, model_based: {constant: 2}}
  - {joint: 4, constant: {beta: 3}, model_based: {constant: 2}}
  - {joint: 5, constant: {beta: 3}, model_based: {constant: 2}}
  - {joint: 6, constant: {beta: 3}, model_based: {constant: 2}}
