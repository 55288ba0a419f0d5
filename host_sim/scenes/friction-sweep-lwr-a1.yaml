# The thesis's Section 2.4.1 friction measurement, simulated: the LWR's A1 moved alone at
# constant velocities (host_sim/trajectories/friction_sweep_lwr_a1.yaml: 23 speeds from
# 0.08 to 1.84 rad/s, both directions), the others held. Logged with --log, it is the input
# of tauguard-friction (docs/identification.md, "Friction from sweeps"): from the commanded
# torque the motor-side friction plus the link side (Table 2.2 plus Table 2.3 here), from
# the joint torque sensor the link side alone (Table 2.3).
#
# Our choices: no model error (the truth is robots/lwr4.yaml plus link_coulomb_Nm), the
# torque sensors of ch5-lwr (0.1 N m bias, 0.05 N m noise, 0.05 N m hysteresis), the PD
# controller of Table 5.6 with gravity compensation; no collision.
format: tauguard-scene-1
name: friction-sweep-lwr-a1
description: A1 constant-velocity friction sweep (Section 2.4.1), collision-free
robot: ../../robots/lwr4.yaml
control_period_s: 0.001
seed: 7
plant:
  substeps: 1
  motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]
  torque_sensor: {bias_Nm: 0.1, noise_Nm: 0.05, hysteresis_Nm: 0.05}
  link_coulomb_Nm: [0.9661, 0.4561, 0.9952, 0.8136, 0.2805, 0.1313, 0.1865]
trajectory: ../trajectories/friction_sweep_lwr_a1.yaml
controller: {kind: pd, preset: lwr_table5_6, gravity_compensation: true}
reaction: none
