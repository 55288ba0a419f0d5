# A slow sweep of the LWR's joint 1 (90 deg in 12 s, the arm bent at joints 2 and 4), for the
# reaction scene: slow enough that a clamping contact builds its force over time rather
# than in the impact.
format: tauguard-trajectory-1
robot: lwr4
description: slow joint-1 sweep with the arm bent, for host_sim/scenes/reaction-lwr.yaml
kind: via_points
via_points:
  t_s: [0, 2, 14]
  q_deg:
    - [0, -30, 60]    # A1
    - [0, 45, 45]     # A2
    - [0, 0, 0]       # E1
    - [0, -60, -60]   # A3
    - [0, 0, 0]       # A4
    - [0, 0, 0]       # A5
    - [0, 0, 0]       # A6
