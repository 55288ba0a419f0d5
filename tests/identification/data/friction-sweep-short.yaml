# host_sim/scenes/friction-sweep-lwr-a1.yaml on the short sweep, for test_friction_command.
format: tauguard-scene-1
name: friction-sweep-short
description: short A1 friction sweep, collision-free
robot: ../../../robots/lwr4.yaml
control_period_s: 0.001
seed: 7
plant:
  substeps: 1
  motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]
  torque_sensor: {bias_Nm: 0.1, noise_Nm: 0.05, hysteresis_Nm: 0.05}
  link_coulomb_Nm: [0.9661, 0.4561, 0.9952, 0.8136, 0.2805, 0.1313, 0.1865]
trajectory: friction_sweep_lwr_a1_short.yaml
controller: {kind: pd, preset: lwr_table5_6, gravity_compensation: true}
reaction: none
