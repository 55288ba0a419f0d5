# Identification data for the validation of docs/identification.md ("Validation on simulated
# robots"): the PUMA 560 with its shipped (Corke) parameters, 0.05 N m torque-sensor noise; no model error, so the truth is the shipped model. 30 minutes of the excitation in ../trajectories/identify_puma_30min.yaml.
# Collision-free. Logged with tauguard-sim --log; toolchain/validate-identification.sh runs it.
format: tauguard-scene-1
name: identify-puma
description: identification data (puma, 30min), collision-free
robot: ../../robots/puma560.yaml
control_period_s: 0.001
seed: 21
plant:
  substeps: 2
  encoder_counts_per_rev: 1048576
  torque_sensor: {bias_Nm: 0, noise_Nm: 0.05, hysteresis_Nm: 0}
trajectory: ../trajectories/identify_puma_30min.yaml
controller: {kind: pid, preset: puma_table5_2, gravity_compensation: true, friction_compensation: true}
reaction: none
