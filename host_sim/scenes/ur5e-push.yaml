# The UR5e (robots/ur5e.urdf, robots/ur5e_detector.yaml) on random motion at its 500 Hz
# cycle with 5 % model error, pushed once on the forearm at 8 s. UR publishes neither its
# controller nor its drives: the PD gains and the plant's reflected rotor inertias (unknown
# to the detector's model, as a real arm's would be until identified) are our choice; the
# rotor inertia is what keeps the light wrist's discrete-time loop at 2 ms steady. The
# detector runs the file's constant thresholds, which are assumed, not calibrated.
format: tauguard-scene-1
name: ur5e-push
description: UR5e, random motion, one 80 N push on the forearm at 8 s
robot: ../../robots/ur5e.urdf
control_period_s: 0.002
duration_s: 12
seed: 4
model_error: {inertial: 0.05, friction: 0.05}
plant:
  motor_inertia_kgm2: [0.6, 0.6, 0.3, 0.1, 0.1, 0.1]
  torque_sensor: {bias_Nm: 0, noise_Nm: 0, hysteresis_Nm: 0}
trajectory: ../trajectories/ur5e_random.yaml
controller: {kind: pd, P: [1500, 1500, 800, 150, 150, 150], D: [60, 60, 30, 6, 6, 6], gravity_compensation: true, friction_compensation: true}
detector:
  families: {constant: [1, 2, 3, 4, 5, 6]}
collisions:
  - {kind: ramp, link: 3, point_m: [-0.2, 0, 0], direction: [0, 0, 1], peak_N: 80, rise_s: 0.05, hold_s: 0.3, fall_s: 0.05, start_s: 8}
