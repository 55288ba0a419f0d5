# What the detector's reaction buys: the LWR (a slow sweep of joint 1, 1 kHz) drives link 4
# into a person's chest (ISO/TS 15066: 25 N/mm, standing fixed, a clamping contact) at 6 s
# and, without a reaction, keeps pushing to follow its path while the person is there (to
# 10 s). Run it three ways and compare the
# peak contact force printed at the end:
#   tauguard-sim host_sim/scenes/reaction-lwr.yaml --reaction none
#   tauguard-sim host_sim/scenes/reaction-lwr.yaml --reaction stop      (hold where detected)
#   tauguard-sim host_sim/scenes/reaction-lwr.yaml --reaction gravity   (gravity compensation only)
format: tauguard-scene-1
name: reaction-lwr
description: a clamping contact with a chest, with and without the detector's reaction
robot: ../../robots/lwr4.yaml
control_period_s: 0.001
duration_s: 11
seed: 3
model_error: {inertial: 0.02, friction: 0.02}
plant:
  substeps: 2
  motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]
  torque_sensor: {bias_Nm: 0.05, noise_Nm: 0.02, hysteresis_Nm: 0.02}
trajectory: ../trajectories/reaction_sweep_lwr.yaml
controller: {kind: pd, preset: lwr_table5_6}
detector:
  families: {constant: [1, 2, 3, 4, 5, 6, 7], constant_sensor: [1, 2, 3, 4, 5, 6, 7]}
reaction: none
collisions:
  - {kind: obstacle, link: 4, point_m: [0, -0.2, 0], region: chest, start_s: 6.0, end_s: 10.0}
