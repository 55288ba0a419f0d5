# Identification data for the validation of docs/identification.md ("Validation on simulated
# robots"): the LWR IV+ with its shipped parameters, Table 2.3 link-side Coulomb friction, 0.1 N m torque-sensor bias and 0.05 N m noise; no model error, so the truth is the shipped model (the rotor inertias the
# plant adds sit on the motor side of the torque sensor, outside what it measures). 30 minutes of the excitation in ../trajectories/identify_lwr_30min.yaml.
# Collision-free. Logged with tauguard-sim --log; toolchain/validate-identification.sh runs it.
format: tauguard-scene-1
name: identify-lwr
description: identification data (lwr, 30min), collision-free
robot: ../../robots/lwr4.yaml
control_period_s: 0.001
seed: 21
plant:
  substeps: 2
  motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]  # motor side of the torque sensor: not in its data
  encoder_counts_per_rev: 1048576
  torque_sensor: {bias_Nm: 0.1, noise_Nm: 0.05, hysteresis_Nm: 0}
  link_coulomb_Nm: [0.9661, 0.4561, 0.9952, 0.8136, 0.2805, 0.1313, 0.1865]
trajectory: ../trajectories/identify_lwr_30min.yaml
controller: {kind: pd, preset: lwr_table5_6, gravity_compensation: true, friction_compensation: true}
reaction: none
