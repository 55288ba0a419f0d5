# The thesis's Chapter 3 experiment (Section 3.6.2), trajectory 3 of 3: the KUKA LWR IV+
# moves joints 1, 2 and 4 (host_sim/trajectories/ch3_lwr_trajectory3.yaml; the three
# trajectories share start and end) and is struck by a human arm at the times of the
# thesis's Table 3.3; model-based thresholds (eq. 3.36, with the generated band of
# robots/lwr4_model_band.yaml: Table 3.1's B_Q and eq. 3.40's 2 % B_Theta) on joints 1, 2
# and 4, the constant ones for comparison. 2 % model error (eq. 3.40's figure).
#
# Our choices (the thesis gives neither): the human arm is ISO/TS 15066's lower arm (40 N/mm,
# 2 kg) as a free mass, met at 0.2 m along link 4 across its motion; the strikes' times are
# Table 3.3's collision times. 1 kHz control with the lwr_table5_6 PD.
format: tauguard-scene-1
name: ch3-lwr-3
description: Chapter 3, trajectory 3, human-arm strikes at Table 3.3's times, model-based thresholds
robot: ../../robots/lwr4.yaml
control_period_s: 0.001
duration_s: 8
seed: 33
model_error: {inertial: 0.02, friction: 0.02}
plant:
  substeps: 2
  motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]
  torque_sensor: {bias_Nm: 0.1, noise_Nm: 0.05, hysteresis_Nm: 0.05}
  link_coulomb_Nm: [0.9661, 0.4561, 0.9952, 0.8136, 0.2805, 0.1313, 0.1865]
trajectory: ../trajectories/ch3_lwr_trajectory3.yaml
controller: {kind: pd, preset: lwr_table5_6}
detector:
  families: {model_based: [1, 2, 4], constant: [1, 2, 4], constant_sensor: [1, 2, 4]}
grace_s: 0.3
collisions:
  - {kind: strike, link: 4, point_m: [0, -0.2, 0], region: lower_arm, start_s: 0.825, end_s: 1.075}
  - {kind: strike, link: 4, point_m: [0, -0.2, 0], region: lower_arm, start_s: 1.656, end_s: 1.906}
  - {kind: strike, link: 4, point_m: [0, -0.2, 0], region: lower_arm, start_s: 2.77, end_s: 3.020}
  - {kind: strike, link: 4, point_m: [0, -0.2, 0], region: lower_arm, start_s: 4.03, end_s: 4.280}
  - {kind: strike, link: 4, point_m: [0, -0.2, 0], region: lower_arm, start_s: 5.175, end_s: 5.425}
  - {kind: strike, link: 4, point_m: [0, -0.2, 0], region: lower_arm, start_s: 5.876, end_s: 6.126}
  - {kind: strike, link: 4, point_m: [0, -0.2, 0], region: lower_arm, start_s: 6.387, end_s: 6.637}
