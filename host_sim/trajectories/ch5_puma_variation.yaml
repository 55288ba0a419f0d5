# A variation of the thesis's Table 5.1 motion for evaluating a calibration fitted on it
# (host_sim/scenes/ch5-puma-free-eval.yaml): the same start pose and joints, in the same
# region of the workspace (joints 2 and 3 in puma560.yaml's convention, as in
# ch5_puma_table5_1_corke.yaml), with other via points and segment times, chosen by hand
# before any calibration was run. Peak speeds stay below 2.2 rad/s and accelerations below
# 8.1 rad/s^2 (quintic segments: 1.875 and 5.77 times the step over its time and squared),
# inside puma560.yaml's assumed 3 rad/s and 10 rad/s^2.
format: tauguard-trajectory-1
robot: puma560
description: a variation of Table 5.1 (other via points and times, same region), for evaluation
kind: via_points
via_points:
  t_s: [0, 1.0, 2.5, 3.5, 5, 6.5, 7.5, 9, 10.5, 12, 13, 14.5, 16]
  q_deg:
    - [0, 0, 30, 10, 0, -20, 0, 40, 20, 0, 0, 35, 0]  # joint 1
    - [90, 90, 70, 50, 90, 80, 60, 90, 75, 55, 90, 65, 90]  # joint 2
    - [-90, -90, -120, -100, -90, -110, -130, -90, -100, -120, -90, -115, -90]  # joint 3
    - [0, 0, 60, 100, 0, 40, 90, 0, 70, 20, 0, 80, 0]  # joint 4
    - [0, 0, 60, 20, 0, 70, 30, 0, 45, 80, 0, 50, 0]  # joint 5
    - [0, 0, 90, 30, 0, 100, 50, 0, 80, 20, 0, 60, 0]  # joint 6
