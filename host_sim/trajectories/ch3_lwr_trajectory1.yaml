# Trajectory 1 of the thesis's Chapter 3 experiment (Section 3.6.1) as tauguard rebuilds it:
# joints 1, 2 and 4 of the LWR move from the same start to the same end as in trajectories
# 1-3 (the three share both), each joint in one direction only (the thesis's condition, so
# that Coulomb friction never reverses), piecewise quintic through via points. The thesis
# shows its trajectories only as a figure (Fig. 3.2), without numbers: these via points are
# ours, with no via point (where the arm rests) within 0.2 s of a Table 3.3 collision time.
# Trajectory 3 moves the joints in shorter, faster pieces (higher accelerations).
format: tauguard-trajectory-1
robot: lwr4
description: Chapter 3 trajectory 1 (joints 1, 2, 4; same start and end as the other two)
kind: via_points
via_points:
  t_s: [0, 1.5, 3.3, 5.0, 7.0]
  q_deg:
    - [-40, -15, 15, 40, 60]   # A1
    - [-20, -5, 10, 30, 40]   # A2
    - [0, 0, 0, 0, 0]   # E1, held
    - [-30, -5, 20, 45, 60]   # A3
    - [0, 0, 0, 0, 0]   # A4, held
    - [0, 0, 0, 0, 0]   # A5, held
    - [0, 0, 0, 0, 0]   # A6, held
