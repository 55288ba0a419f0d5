# ch5-puma-shaft without its two strikes: the collision-free swing that the thresholds of
# the shaft scene are fitted to (issue 6, toolchain/calibrate-ch5-puma.sh;
# docs/calibration.md). The same robot (seed 52 draws the same 15 % model error),
# trajectory, controller and detector; only the human arms are gone.
format: tauguard-scene-1
name: ch5-puma-shaft-free
description: ch5-puma-shaft without its strikes, the calibration training run
robot: ../../robots/puma560_shaft.yaml
control_period_s: 0.001
duration_s: 7
seed: 52
model_error: {inertial: 0.15, friction: 0.15}
plant:
  encoder_counts_per_rev: 1048576
  torque_sensor: {bias_Nm: 0, noise_Nm: 0, hysteresis_Nm: 0}
trajectory: ../trajectories/ch5_puma_shaft_joint1.yaml
controller: {kind: pid, preset: puma_table5_2}
detector:
  families: {constant: [1, 2, 3], time_variant: [1, 2, 3]}
