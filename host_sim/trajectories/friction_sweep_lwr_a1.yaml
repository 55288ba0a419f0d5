# Constant-velocity friction sweep of the LWR's A1, after the thesis's Section 2.4.1 (each
# joint moved alone at constant velocities from -2 to 2 rad/s in steps of 0.16 rad/s; the
# others held at zero). The 13 magnitudes 0.08, 0.24, ..., 2.0 rad/s are run up and down,
# which gives the thesis's 26 velocities -2, -1.84, ..., 2. The range (+-160 deg) and the
# 10 rad/s^2 blends are tauguard's choice (the thesis does not give them).
# LIMIT FINDING: the thesis's top speed 2 rad/s exceeds A1's velocity limit in robots/lwr4.yaml
# (110 deg/s = 1.92 rad/s; A2 likewise), so this file stops at 1.84 rad/s.
format: tauguard-trajectory-1
robot: lwr4
description: A1 constant-velocity sweep for friction identification (Section 2.4.1)
kind: sweep
sweep:
  joint: 1
  from_deg: -160
  to_deg: 160
  speed_range_rad_s: {first: 0.08, step: 0.16, last: 1.84}
  acceleration_rad_s2: 10
  dwell_s: 0.5
