# Random quintic motion of the LWR's joints 1-4 for the Chapter 4 scene (the thesis's
# excitation: "fifth-order polynomial trajectories between random set points"), 200 s.
# Joints 5-7 stay at 0.
format: tauguard-trajectory-1
robot: lwr4
description: Chapter 4 random quintic motion, joints 1-4
kind: random_quintic
random_quintic:
  seed: 4
  duration_s: 200
  joints: [1, 2, 3, 4]
  margin_deg: 25
  speed_fraction: 0.4
  min_segment_s: 2
