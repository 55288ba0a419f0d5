# The thesis's Section 5.4.1 simulation, rebuilt: the PUMA 560 follows Table 5.1 four times (in
# puma560.yaml's convention and limits: host_sim/trajectories/ch5_puma_table5_1_corke.yaml
# says what changed and why) under the Table 5.2 PID with gravity and friction compensation,
# with up to 15 % error in every inertial and friction parameter (LuGre on joints 1-3),
# K_I = 20, and is hit nine times at the end effector; time-variant thresholds (eq. 5.33,
# Table 5.3) against the constant ones (Section 5.4.1), joints 1-3 (Table 5.4).
#
# Our choices: the thesis's collision forces were recorded by an ATI sensor and are not
# printed; here they are half-sine impulses of 0.15 s at 0.1 m along link 6's axis, of 8 to
# 50 N in a fixed mixed order and directions, chosen before running. 1 kHz (the thesis does
# not give the simulation's step). The two human-arm strikes of Section 5.4.2, with the
# 2.86 kg shaft in the detector's model too, are the scene ch5-puma-shaft.yaml.
format: tauguard-scene-1
name: ch5-puma
description: Table 5.1 trajectory, 9 end-effector impulses, time-variant vs constant thresholds (Table 5.4)
robot: ../../robots/puma560.yaml
control_period_s: 0.001
duration_s: 21
seed: 5
model_error: {inertial: 0.15, friction: 0.15}
plant:
  encoder_counts_per_rev: 1048576
  torque_sensor: {bias_Nm: 0, noise_Nm: 0, hysteresis_Nm: 0}
trajectory: ../trajectories/ch5_puma_table5_1_corke.yaml
controller: {kind: pid, preset: puma_table5_2}
detector:
  families: {constant: [1, 2, 3], time_variant: [1, 2, 3]}
collisions:
  - {kind: impulse, link: 6, point_m: [0, 0, 0.1], direction: [1, 0, 0], peak_N: 25, duration_s: 0.15, start_s: 1.1}
  - {kind: impulse, link: 6, point_m: [0, 0, 0.1], direction: [0, 1, 0], peak_N: 12, duration_s: 0.15, start_s: 3.3}
  - {kind: impulse, link: 6, point_m: [0, 0, 0.1], direction: [-1, 0, 0], peak_N: 40, duration_s: 0.15, start_s: 5.6}
  - {kind: impulse, link: 6, point_m: [0, 0, 0.1], direction: [0, -1, 0], peak_N: 18, duration_s: 0.15, start_s: 7.9}
  - {kind: impulse, link: 6, point_m: [0, 0, 0.1], direction: [1, 0, 0], peak_N: 8, duration_s: 0.15, start_s: 10.2}
  - {kind: impulse, link: 6, point_m: [0, 0, 0.1], direction: [0, 1, 0], peak_N: 30, duration_s: 0.15, start_s: 12.4}
  - {kind: impulse, link: 6, point_m: [0, 0, 0.1], direction: [-1, 0, 0], peak_N: 15, duration_s: 0.15, start_s: 14.6}
  - {kind: impulse, link: 6, point_m: [0, 0, 0.1], direction: [0, -1, 0], peak_N: 50, duration_s: 0.15, start_s: 16.9}
  - {kind: impulse, link: 6, point_m: [0, 0, 0.1], direction: [1, 0, 0], peak_N: 20, duration_s: 0.15, start_s: 19.1}
