# Thesis Table 5.8 (Sotoudehnejad 2013, "Trajectory Points of KUKA-LWR"): the via points of
# the Chapter 5 collision experiment, quintic between points; joints 1-3 moved, joints 4-7
# held at 0 (Table 5.6: "joints 4-7 held at zero"). Transcribed from
# ../shared/reference/thesis-data.yaml (lwr4.trajectory_ch5), degrees, unchanged.
#
# LIMIT FINDINGS against robots/lwr4.yaml (tests/host_sim/test_motion_file.cpp checks them):
#   - Positions: within the limits, but close: A1 reaches +-168 deg (limit +-170, 2 deg
#     left), A2 +-115 deg (limit +-120, 5 deg left), E1 +-169 deg (limit +-170, 1 deg left).
#     A controller's tracking error of more than 1 deg on E1 at 169 deg hits the limit.
#   - Peak velocities (quintic 15 D / (8 T)): A1 56.3 deg/s (t = 122..133 s, limit 110),
#     A2 35.4 deg/s (t = 27..36 s, limit 110), E1 48.8 deg/s (t = 133..146 s, limit 128):
#     about half the limits or less.
#   - Peak accelerations: 0.28 rad/s^2 (the first segment, 25 deg in 3 s), far below the
#     (assumed) 10 rad/s^2.
format: tauguard-trajectory-1
robot: lwr4
description: thesis Table 5.8, KUKA LWR IV+ via points (Chapter 5 collision experiment)
kind: via_points
via_points:
  t_s: [0, 3, 15, 27, 36, 47, 56, 69, 83, 96, 107, 122, 133, 146, 160]
  q_deg:   # one row per joint, one angle per time
    - [0, 25, -168, 27, 0, 168, 0, 168, -55, 34, -165, 165, -165, 165, 27]   # A1
    - [0, 25, -6, -70, 100, -37, 115, 6, 4, -4, -115, 115, -85, -85, -70]    # A2
    - [0, 25, 88, -70, 44, -88, -168, -88, 1, -1, 169, -169, -169, 169, -70] # E1
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]   # A3, held
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]   # A4, held
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]   # A5, held
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]   # A6, held
