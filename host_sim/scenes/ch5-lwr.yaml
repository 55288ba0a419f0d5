# The thesis's Section 5.5 experiment, simulated: the KUKA LWR IV+ follows the Table 5.8
# trajectory (joints 1-3, quintic between via points, joints 4-7 held at zero) under the
# Table 5.6 PD controller at the 3 ms sample time, K_I = 20, and is pushed 10 times on its
# second link; time-variant thresholds (eq. 5.39, Table 5.7) against the constant ones
# (eq. 5.32, beta of Table 5.7), on joints 1-3 (Table 5.9).
#
# What the thesis does not give, and what we chose (before running, not to match Table 5.9):
# - The pushes: the thesis's were by hand, of unrecorded force. Here each is a ramp
#   (0.15 s rise, 0.3 s hold, 0.15 s fall) at 0.2 m along link 2, across the link (the link
#   frame's x axis, so about 0.2 m x F on joint 2), of peak 9 to 35 N in a fixed mixed order,
#   starting 0.1 s before the times at which the thesis's detector fired.
# - The model error: up to 15 % on every inertial and friction parameter (Chapter 5's
#   figure for the PUMA; the thesis identified the LWR, whose residual error is unknown).
# - The sensors: 2^20 encoder counts per revolution; joint torque sensors with 0.1 N m
#   bias, 0.05 N m noise and 0.05 N m hysteresis; the link-side Coulomb friction of
#   Table 2.3 on the true plant.
# - The thresholds: as the thesis did, fitted to collision-free runs of this motion on this
#   robot (ch5-lwr-free.yaml, other sensor noise), by tauguard-calibrate; the fit is
#   calibrations/ch5-lwr.yaml, which the main job (toolchain/run-main.sh) makes again and a
#   test keeps equal to it. ch5-lwr-table5-7.yaml is this scene with Table 5.7's published
#   values instead, uncalibrated.
format: tauguard-scene-1
name: ch5-lwr
description: Table 5.8 trajectory, 10 pushes on link 2, time-variant vs constant thresholds (Table 5.9)
robot: ../../robots/lwr4.yaml
control_period_s: 0.003
seed: 1
model_error: {inertial: 0.15, friction: 0.15}
plant:
  substeps: 2
  motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]
  encoder_counts_per_rev: 1048576
  torque_sensor: {bias_Nm: 0.1, noise_Nm: 0.05, hysteresis_Nm: 0.05}
  link_coulomb_Nm: [0.9661, 0.4561, 0.9952, 0.8136, 0.2805, 0.1313, 0.1865]
trajectory: ../trajectories/ch5_lwr_table5_8.yaml
controller: {kind: pd, preset: lwr_table5_6, gravity_compensation: true, friction_compensation: true}
detector:
  velocity_filter: butterworth5_20hz_333hz
  families: {constant: [1, 2, 3], time_variant: [1, 2, 3]}
  calibration: calibrations/ch5-lwr.yaml
reaction: none
collisions:
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 12, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 3.26}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 9, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 7.29}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [-1, 0, 0], peak_N: 15, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 21.73}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 30, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 28.33}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [-1, 0, 0], peak_N: 25, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 38.82}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 20, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 50.08}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [-1, 0, 0], peak_N: 10, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 62.49}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 35, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 76.03}
  - {kind: impulse, link: 2, point_m: [0, 0.2, 0], direction: [-1, 0, 0], peak_N: 18, duration_s: 0.2, start_s: 97.74}
  - {kind: impulse, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 14, duration_s: 0.2, start_s: 98.12}
# Table 5.9 as published: the time-variant column is the detection time, the constant
# column the delay after the time-variant detection; no false alarm is listed.
reference:
  source: the thesis's Table 5.9
  note: >-
    Why they may differ: Table 5.9 is the real LWR pushed by hand, with forces and contact
    times unrecorded; these pushes are 9 to 35 N chosen before running (the scene's header),
    started 0.1 s before Table 5.9's detection times, so a push near a band's edge can fall
    either side, and the two runs' delays are not comparable contact by contact.
  families:
    time_variant: {detected_at_s: [3.36, 7.39, 21.83, 28.43, 38.92, 50.18, 62.59, 76.13, 97.84, 98.22]}
    constant: {after: time_variant, delay_s: [missed, missed, missed, 0.01, 0.03, 0.42, missed, 0.05, 0.06, missed]}
  false_alarms: {time_variant: 0, constant: 0}
