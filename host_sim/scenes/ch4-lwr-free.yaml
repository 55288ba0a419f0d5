# ch4-lwr without its collisions: the collision-free motion the Chapter 4 thresholds are
# fitted to (issue 6, toolchain/calibrate-ch4-lwr.sh; docs/calibration.md). The same robot
# as ch4-lwr (seed 4 draws the same 5 % model error and the same sensor bias), plant,
# trajectory (host_sim/trajectories/ch4_random_lwr.yaml, random quintics on joints 1-4,
# the thesis's "fifth-order-polynomial trajectories between random set points"), controller
# and detector; only the 6 strikes and the 18 pushes are gone.
format: tauguard-scene-1
name: ch4-lwr-free
description: ch4-lwr without collisions (200 s of random quintics), the Chapter 4 calibration training run
robot: ../../robots/lwr4.yaml
control_period_s: 0.001
duration_s: 200
seed: 4
model_error: {inertial: 0.05, friction: 0.05}
plant:
  substeps: 2
  motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]
  encoder_counts_per_rev: 1048576
  torque_sensor: {bias_Nm: 0.1, noise_Nm: 0.05, hysteresis_Nm: 0.05}
  link_coulomb_Nm: [0.9661, 0.4561, 0.9952, 0.8136, 0.2805, 0.1313, 0.1865]
trajectory: ../trajectories/ch4_random_lwr.yaml
controller: {kind: pd, preset: lwr_table5_6}
detector:
  families: {constant: [1, 2, 3, 4, 5, 6, 7], constant_sensor: [1, 2, 3, 4, 5, 6, 7], time_variant: [1, 2, 3]}
