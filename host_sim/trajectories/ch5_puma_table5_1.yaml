# Thesis Table 5.1 (Sotoudehnejad 2013, "Simulated Trajectory Points"): the PUMA 560 via
# points of the Chapter 5 simulation, quintic between points (Section 5.4.1). Transcribed
# from ../shared/reference/thesis-data.yaml (puma560.trajectory_ch5), degrees, unchanged.
#
# LIMIT FINDINGS against robots/puma560.yaml (tests/host_sim/test_motion_file.cpp checks them):
#   - Positions: joint 2 is at -90 deg (limit [-45, 225]), joint 3 at 90 and 135 deg (limit
#     [-225, 45]) and joint 4 reaches 180 deg (limit [-110, 170]): the table VIOLATES the
#     position limits of puma560.yaml (Corke's convention, limits of Wang & Chen 1991). In
#     that convention (0, 90, -90) deg is the "ready" pose, arm up; the table's (0, -90, 90)
#     is its mirror image, so the thesis most likely uses another sign convention for joints
#     2 and 3 (it does not state its convention). Joint 4's 180 deg is over the limit in any
#     sign convention of that range.
#   - Peak velocities (quintic 15 D / (8 T) over 1.25 s segments): joint 4 4.71 rad/s and
#     joint 6 3.53 rad/s exceed the ASSUMED 3 rad/s limit of puma560.yaml; joint 4's peak
#     acceleration 11.6 rad/s^2 exceeds the ASSUMED 10 rad/s^2.
format: tauguard-trajectory-1
robot: puma560
description: thesis Table 5.1, PUMA 560 via points (Chapter 5 simulation)
kind: via_points
via_points:
  t_s: [0, 1.25, 2.5, 3.75, 5]
  q_deg:                       # one row per joint, one angle per time
    - [0, 0, 45, 0, 0]         # joint 1
    - [-90, -90, -90, -45, -90]  # joint 2
    - [90, 90, 135, 90, 90]    # joint 3
    - [0, 0, 0, 180, 0]        # joint 4
    - [0, 0, 90, 0, 0]         # joint 5
    - [0, 0, 135, 0, 0]        # joint 6
