# A short scene for CI's regression check (tests/host_sim/test_scene_regression.cpp): the
# LWR on random quintic motion of joints 1-4 at 1 kHz with 2 % model error, collision-free
# for 8 s, then one clearly large push (40 N at 0.2 m along link 4, 8 N m on joint 4,
# more on the joints before it) at 8.5 s. The check's margins are loose on purpose: no false alarm of the constant
# threshold in the collision-free part, and the push detected.
format: tauguard-scene-1
name: ci-short-lwr
description: CI regression scene, 8 s collision-free random motion then one large push
robot: ../../robots/lwr4.yaml
control_period_s: 0.001
duration_s: 10
seed: 3
model_error: {inertial: 0.02, friction: 0.02}
plant:
  substeps: 1
  motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]
  torque_sensor: {bias_Nm: 0.05, noise_Nm: 0.02, hysteresis_Nm: 0.02}
trajectory: ../trajectories/ci_random_lwr.yaml
controller: {kind: pd, preset: lwr_table5_6}
detector:
  families: {constant: [1, 2, 3, 4, 5, 6, 7], constant_sensor: [1, 2, 3, 4, 5, 6, 7], time_variant: [1, 2, 3]}
collisions:
  - {kind: ramp, link: 4, point_m: [0, -0.2, 0], direction: [1, 0, 0], peak_N: 40, rise_s: 0.1, hold_s: 0.3, fall_s: 0.1, start_s: 8.5}
