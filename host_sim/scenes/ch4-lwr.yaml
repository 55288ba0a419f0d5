# The thesis's Chapter 4 experiments, simulated: the KUKA LWR IV+ on random quintic motion of
# joints 1-4 (Chapter 4's excitation), at 1 kHz through the FRI-like PD of Table 2.1 scaled
# as Table 5.6 (preset lwr_table5_6), with
# - six strikes of the flange (link 7, 0.1 m out) on a head: the ISO/TS 15066 skull region
#   (150 N/mm, 4.4 kg) as a free mass that the robot pushes away (the Hybrid III dummy head
#   of Table 4.4); each placed where the flange is on the reference at its time, across its
#   motion there, at mid-segment times of the random motion (0.4 to 0.8 m/s);
# - 18 pushes on link 2 (Table 4.3's 18 collisions "on joint 2"), ramps of 0.6 s at 0.2 m
#   along the link, of 8 to 40 N in a fixed mixed order chosen before running.
# Compared: constant thresholds on r (eq. 4.4) and on r_s (eq. 4.9), and the time-variant
# ones. The velocity-based thresholds of Chapter 4 need velocity-indexed tables fitted to
# collision-free data, so they are not enabled here: toolchain/calibrate-ch4-lwr.sh fits
# them to ch4-lwr-free.yaml and reruns this scene with them (docs/calibration.md).
format: tauguard-scene-1
name: ch4-lwr
description: random quintic motion, 6 head strikes and 18 pushes on link 2 (Tables 4.3, 4.4)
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
collisions:
  - {kind: strike, link: 7, point_m: [0, 0, 0.1], region: skull, start_s: 14.0, end_s: 15.5}
  - {kind: strike, link: 7, point_m: [0, 0, 0.1], region: skull, start_s: 40.0, end_s: 41.5}
  - {kind: strike, link: 7, point_m: [0, 0, 0.1], region: skull, start_s: 47.0, end_s: 48.5}
  - {kind: strike, link: 7, point_m: [0, 0, 0.1], region: skull, start_s: 69.5, end_s: 71.0}
  - {kind: strike, link: 7, point_m: [0, 0, 0.1], region: skull, start_s: 81.0, end_s: 82.5}
  - {kind: strike, link: 7, point_m: [0, 0, 0.1], region: skull, start_s: 94.5, end_s: 96.0}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 10, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 102.3}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [-1, 0, 0], peak_N: 25, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 107.7}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 14, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 113.1}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [-1, 0, 0], peak_N: 35, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 118.5}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 8, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 123.9}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [-1, 0, 0], peak_N: 20, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 129.3}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 30, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 134.7}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [-1, 0, 0], peak_N: 12, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 140.1}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 18, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 145.5}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [-1, 0, 0], peak_N: 40, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 150.9}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 9, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 156.3}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [-1, 0, 0], peak_N: 22, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 161.7}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 16, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 167.1}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [-1, 0, 0], peak_N: 28, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 172.5}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 11, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 177.9}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [-1, 0, 0], peak_N: 33, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 183.3}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [1, 0, 0], peak_N: 15, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 188.7}
  - {kind: ramp, link: 2, point_m: [0, 0.2, 0], direction: [-1, 0, 0], peak_N: 24, rise_s: 0.15, hold_s: 0.3, fall_s: 0.15, start_s: 194.1}
