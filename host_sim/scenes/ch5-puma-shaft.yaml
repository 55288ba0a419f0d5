# The thesis's Section 5.4.2, rebuilt: the PUMA 560 holds a 2.86 kg aluminium shaft
# (robots/puma560_shaft.yaml: the detector's model knows it, with the same 15 % error on
# every inertial and friction parameter as ch5-puma) and strikes a human arm twice by
# rotating joint 1, at 0.307 and 0.423 m/s; Table 5.3's time-variant thresholds against
# the constant ones, joints 1-3 (Table 5.5, Figure 5.9).
#
# Our choices (the thesis gives neither the poses nor the arm's placement): the motion of
# host_sim/trajectories/ch5_puma_shaft_joint1.yaml; the arm is the ISO/TS 15066 lower arm
# (40 N/mm, 2 kg) as a free mass, met 0.45 m along the shaft (1.196 m from joint 1's
# axis), across the shaft's motion. The first strike comes on the way out at the time the
# reference speed there is 0.307 m/s (q1' = 0.257 rad/s), the second on the way back at
# 0.423 m/s (0.354 rad/s): the quintic's speed is (40 deg / 2.5 s)(30 u^2 - 60 u^3 +
# 30 u^4) at u = (t - t0) / 2.5, which gives t = 1.065 s and t = 4.222 s. The thesis's
# two strikes were 60 ms apart (the arm bounced back); ours are separate strikes on
# separate arms, so each delay is measured from a contact that starts from rest.
format: tauguard-scene-1
name: ch5-puma-shaft
description: PUMA 560 with a 2.86 kg shaft, two human-arm strikes by joint 1 (Table 5.5)
robot: ../../robots/puma560_shaft.yaml
control_period_s: 0.001
duration_s: 7
seed: 52
model_error: {inertial: 0.15, friction: 0.15}
plant:
  encoder_counts_per_rev: 1048576
  torque_sensor: {bias_Nm: 0, noise_Nm: 0, hysteresis_Nm: 0}
trajectory: ../trajectories/ch5_puma_shaft_joint1.yaml
controller: {kind: pid, preset: puma_table5_2}
detector:
  families: {constant: [1, 2, 3], time_variant: [1, 2, 3]}
collisions:
  - {kind: strike, link: 6, point_m: [0, 0, 0.45], region: lower_arm, start_s: 1.065, end_s: 1.6}
  - {kind: strike, link: 6, point_m: [0, 0, 0.45], region: lower_arm, start_s: 4.222, end_s: 4.8}
