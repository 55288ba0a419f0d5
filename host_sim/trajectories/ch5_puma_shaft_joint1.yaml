# The motion of the thesis's Section 5.4.2 human-arm strikes: "the collisions with the human
# arm were constructed by rotating the first joint of PUMA 560, while keeping the other
# joints at constant relative positions". The thesis gives no poses; ours (ASSUMED): the arm
# reaches forward with the shaft of robots/puma560_shaft.yaml level and pointing away from
# the base (joints 2, 3 at 45 and -135 deg in puma560.yaml's convention: the wrist centre
# 0.74 m out and 0.29 m above the shoulder, link 6's z axis horizontal), and joint 1 swings
# 40 deg out and back, rest to rest, 2.5 s each way.
format: tauguard-trajectory-1
robot: puma560_shaft
description: joint 1 swings 40 deg out and back with the shaft level; joints 2-6 held (section 5.4.2)
kind: via_points
via_points:
  t_s: [0, 0.5, 3.0, 3.5, 6.0, 7.0]
  q_deg:
    - [0, 0, 40, 40, 0, 0]  # joint 1
    - [45, 45, 45, 45, 45, 45]  # joint 2
    - [-135, -135, -135, -135, -135, -135]  # joint 3
    - [0, 0, 0, 0, 0, 0]  # joint 4
    - [0, 0, 0, 0, 0, 0]  # joint 5
    - [0, 0, 0, 0, 0, 0]  # joint 6
