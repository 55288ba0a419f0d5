# The Franka Emika Panda (robots/panda.yaml, robots/panda_detector.yaml) on random motion at
# 1 kHz with 5 % model error, its plant's friction Gaz et al.'s sigmoid, pushed once on
# link 4 at 8 s. Franka publishes neither its controller nor its drives: the PD gains and
# the plant's reflected rotor inertias (unknown to the detector's model, as a real arm's
# would be until identified) are our choice. The detector runs the file's constant
# thresholds on r and r_s, which are assumed, not calibrated.
format: tauguard-scene-1
name: panda-push
description: Panda, random motion, one 40 N push on link 4 at 8 s
robot: ../../robots/panda.yaml
control_period_s: 0.001
duration_s: 12
seed: 6
model_error: {inertial: 0.05, friction: 0.05}
plant:
  motor_inertia_kgm2: [0.4, 0.4, 0.3, 0.3, 0.1, 0.1, 0.1]
  torque_sensor: {bias_Nm: 0.02, noise_Nm: 0.01, hysteresis_Nm: 0.01}
trajectory: ../trajectories/panda_random.yaml
controller: {kind: pd, P: [800, 800, 600, 600, 150, 100, 50], D: [40, 40, 30, 30, 10, 8, 4], gravity_compensation: true, friction_compensation: true}
detector:
  families: {constant: [1, 2, 3, 4, 5, 6, 7], constant_sensor: [1, 2, 3, 4, 5, 6, 7]}
collisions:
  - {kind: ramp, link: 4, point_m: [0.05, 0, 0], direction: [0, 1, 0], peak_N: 40, rise_s: 0.05, hold_s: 0.3, fall_s: 0.05, start_s: 8}
