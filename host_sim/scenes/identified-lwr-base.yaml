# The robot of issue 9's detection campaign (docs/identification.md, "Detection with the
# identified model"; toolchain/validate-identification.sh runs it): the LWR IV+ of
# identify-lwr.yaml, whose data the identified model robots/identified/lwr4_identified.yaml
# was fitted to. No model error, so the plant is the shipped model, the truth the
# identification is measured against; the detector runs either that true model (lwr4) or
# the identified one (tauguard-sim --detector-model lwr4_identified). Otherwise the
# sensitivity study's base scene (sensitivity-lwr-base.yaml): link-side Coulomb friction of
# Table 2.3, torque sensors with bias, noise and hysteresis, the assumed rotor inertia,
# 1 kHz, the Table 5.6 PD, the five families fitted to collision-free data on all joints
# except the time-variant and velocity-based bands on r, which watch the moving joints 1-4
# (toolchain/sensitivity-lwr.sh has tauguard-calibrate --held-joints defaults fit no band on r
# of a held joint: docs/calibration.md, "Held joints").
format: tauguard-scene-1
name: identified-lwr-base
description: the identification truth (no model error) with the sensitivity study's five families
robot: ../../robots/lwr4.yaml
control_period_s: 0.001
duration_s: 10
seed: 1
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
