# The evaluation run of the Chapter 4 calibration (toolchain/calibrate-ch4-lwr.sh): the
# ch4-lwr robot (seed 4: the same model error and sensor bias), plant, controller and
# detector, collision-free, on another random quintic trajectory of the same kind and speeds
# (host_sim/trajectories/ch4_random_lwr_eval.yaml), so that a fit that only memorised the
# training motion shows up as false alarms here.
format: tauguard-scene-1
name: ch4-lwr-free-eval
description: collision-free random quintics on other set points (100 s), the Chapter 4 calibration evaluation run
robot: ../../robots/lwr4.yaml
control_period_s: 0.001
duration_s: 100
seed: 4
model_error: {inertial: 0.05, friction: 0.05}
plant:
  substeps: 2
  motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]
  encoder_counts_per_rev: 1048576
  torque_sensor: {bias_Nm: 0.1, noise_Nm: 0.05, hysteresis_Nm: 0.05}
  link_coulomb_Nm: [0.9661, 0.4561, 0.9952, 0.8136, 0.2805, 0.1313, 0.1865]
trajectory: ../trajectories/ch4_random_lwr_eval.yaml
controller: {kind: pd, preset: lwr_table5_6}
detector:
  families: {constant: [1, 2, 3, 4, 5, 6, 7], constant_sensor: [1, 2, 3, 4, 5, 6, 7], time_variant: [1, 2, 3]}
