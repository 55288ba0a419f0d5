# The robot of the sensitivity study (issue 6, docs/results/sensitivity.md): the KUKA LWR IV+ as in
# ch4-lwr (5 % model error, the link-side Coulomb friction of Table 2.3 that the motor-torque
# observer does not model, torque sensors with bias, noise and hysteresis, the assumed rotor
# inertia, 1 kHz, the Table 5.6 PD), watched by every threshold family that is fitted to
# collision-free data: constant on r and r_s, time-variant (eq. 5.39), velocity-based on r
# and r_s, on all seven joints except the time-variant and velocity-based bands on r, which
# watch the moving joints 1-4. The motion holds joints 5-7 still, and the study has
# tauguard-calibrate (--held-joints defaults, toolchain/sensitivity-lwr.sh)
# fit no band on r of a held joint (docs/calibration.md, "Held joints"): there the constant
# band on r keeps the defaults' 2.5 N m, and the other two have no default band (zero: every
# cycle would cross). (Changed on 2026-12-20 after the first evaluation, which fitted r
# bands of 0.2-33 mN m on the held joints: docs/results/sensitivity.md gives both.)
# The model-based family is left out: its band comes from
# B_Q and B_Theta on trajectories (tauguard-band), not from these logs, and without the
# fitted friction it raises false alarms at every rest (docs/results/host-sim.md, "ch3-lwr").
# Campaigns replace the trajectory (random quintics), the collisions and the duration.
# One RK4 sub-step per 1 ms period (ch4-lwr uses 2): 1.7 times faster, and on a 60-collision
# probe of sensitivity-lwr.yaml every family's detections and delays were the same as with 2;
# the plant refuses a sub-step too long for any of its stiff modes (host_sim/plant/README.md).
format: tauguard-scene-1
name: sensitivity-lwr-base
description: the LWR of the sensitivity campaigns, five calibrated families (on r, time-variant and velocity-based on the moving joints 1-4)
robot: ../../robots/lwr4.yaml
control_period_s: 0.001
duration_s: 10
seed: 1
model_error: {inertial: 0.05, friction: 0.05}
plant:
  substeps: 1
  motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]
  encoder_counts_per_rev: 1048576
  torque_sensor: {bias_Nm: 0.1, noise_Nm: 0.05, hysteresis_Nm: 0.05}
  link_coulomb_Nm: [0.9661, 0.4561, 0.9952, 0.8136, 0.2805, 0.1313, 0.1865]
trajectory: ../trajectories/ci_random_lwr.yaml
controller: {kind: pd, preset: lwr_table5_6}
detector:
  families:
    constant: [1, 2, 3, 4, 5, 6, 7]
    constant_sensor: [1, 2, 3, 4, 5, 6, 7]
    time_variant: [1, 2, 3, 4]
    velocity: [1, 2, 3, 4]
    velocity_sensor: [1, 2, 3, 4, 5, 6, 7]
reaction: none
