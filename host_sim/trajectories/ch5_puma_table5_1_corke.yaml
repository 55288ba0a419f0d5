# Thesis Table 5.1 (the PUMA 560 via points of the Chapter 5 simulation, Section 5.4.1),
# brought inside robots/puma560.yaml, which the table itself is not (ch5_puma_table5_1.yaml
# beside this file keeps the table as printed and lists what it violates):
#   - joints 2 and 3 change sign: the table's (0, -90, 90) deg start is the mirror image of
#     the arm-up "ready" pose (0, 90, -90) of Corke's convention, which puma560.yaml uses;
#     the thesis states no convention, so we take it as the same poses in a mirrored one;
#   - joint 4's 180 deg and joint 6's 135 deg become 110 deg: as printed they need 4.71 and
#     3.53 rad/s (and 11.6 rad/s^2) in 1.25 s, beyond the 3 rad/s and 10 rad/s^2 that
#     puma560.yaml ASSUMES and the generated fixed-point model's ranges are proven for;
#     110 deg needs 2.88 rad/s. Joint 4's 180 deg is also beyond its 170 deg limit.
#   - the table's 5 s are played four times over (it starts and ends in the same pose), so
#     that a scene has collision-free motion between its collisions.
# The thesis evaluates joints 1-3 only; the wrist's smaller swing changes their dynamics
# only through the wrist's small inertia.
format: tauguard-trajectory-1
robot: puma560
description: thesis Table 5.1 four times, in puma560.yaml's convention and limits (joints 2, 3 mirrored; wrist swings 110 deg)
kind: via_points
via_points:
  t_s: [0, 1.25, 2.5, 3.75, 5, 6.25, 7.5, 8.75, 10, 11.25, 12.5, 13.75, 15, 16.25, 17.5, 18.75, 20]
  q_deg:
    - [0, 0, 45, 0, 0, 0, 45, 0, 0, 0, 45, 0, 0, 0, 45, 0, 0]  # joint 1
    - [90, 90, 90, 45, 90, 90, 90, 45, 90, 90, 90, 45, 90, 90, 90, 45, 90]  # joint 2 (table: -90, -90, -90, -45, -90)
    - [-90, -90, -135, -90, -90, -90, -135, -90, -90, -90, -135, -90, -90, -90, -135, -90, -90]  # joint 3 (table: 90, 90, 135, 90, 90)
    - [0, 0, 0, 110, 0, 0, 0, 110, 0, 0, 0, 110, 0, 0, 0, 110, 0]  # joint 4 (table: 180)
    - [0, 0, 90, 0, 0, 0, 90, 0, 0, 0, 90, 0, 0, 0, 90, 0, 0]  # joint 5
    - [0, 0, 110, 0, 0, 0, 110, 0, 0, 0, 110, 0, 0, 0, 110, 0, 0]  # joint 6 (table: 135)
