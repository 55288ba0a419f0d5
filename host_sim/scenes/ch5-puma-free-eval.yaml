# The evaluation run of the ch5-puma calibration (toolchain/calibrate-ch5-puma.sh): the same
# robot (seed 5: the same model error as ch5-puma and ch5-puma-free), controller and
# detector, collision-free, on another via-point trajectory of the same kind and region
# (host_sim/trajectories/ch5_puma_variation.yaml), so that a fit that only memorised the
# training trajectory shows up as false alarms here.
format: tauguard-scene-1
name: ch5-puma-free-eval
description: collision-free variation of the Table 5.1 motion on the ch5-puma robot, the calibration evaluation run
robot: ../../robots/puma560.yaml
control_period_s: 0.001
duration_s: 17
seed: 5
model_error: {inertial: 0.15, friction: 0.15}
plant:
  encoder_counts_per_rev: 1048576
  torque_sensor: {bias_Nm: 0, noise_Nm: 0, hysteresis_Nm: 0}
trajectory: ../trajectories/ch5_puma_variation.yaml
controller: {kind: pid, preset: puma_table5_2}
detector:
  families: {constant: [1, 2, 3], time_variant: [1, 2, 3]}
