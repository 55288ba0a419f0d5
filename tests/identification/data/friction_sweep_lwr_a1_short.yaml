# A short A1 sweep for test_friction_command (about 35 s): five speeds, 0.2 to 1.8 rad/s,
# over +-50 deg, both directions. The full sweep of Section 2.4.1 is
# host_sim/trajectories/friction_sweep_lwr_a1.yaml.
format: tauguard-trajectory-1
robot: lwr4
description: short A1 constant-velocity sweep for the friction command's test
kind: sweep
sweep:
  joint: 1
  from_deg: -50
  to_deg: 50
  speed_range_rad_s: {first: 0.2, step: 0.4, last: 1.8}
  acceleration_rad_s2: 10
  dwell_s: 0.3
