# ch5-puma without its collisions: the collision-free motion that the thresholds are fitted
# to (issue 6, toolchain/calibrate-ch5-puma.sh; docs/calibration.md). The same robot as
# ch5-puma (seed 5 draws the same 15 % model error), trajectory, controller and detector;
# only the nine impulses are gone.
format: tauguard-scene-1
name: ch5-puma-free
description: ch5-puma without collisions (Table 5.1 four times), the calibration training run
robot: ../../robots/puma560.yaml
control_period_s: 0.001
duration_s: 21
seed: 5
model_error: {inertial: 0.15, friction: 0.15}
plant:
  encoder_counts_per_rev: 1048576
  torque_sensor: {bias_Nm: 0, noise_Nm: 0, hysteresis_Nm: 0}
trajectory: ../trajectories/ch5_puma_table5_1_corke.yaml
controller: {kind: pid, preset: puma_table5_2}
detector:
  families: {constant: [1, 2, 3], time_variant: [1, 2, 3]}
