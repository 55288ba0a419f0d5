# Random quintic motion of the LWR's joints 1-4 (the motion of the thesis's Chapters 3 and
# 4: rest-to-rest quintics between random set points inside the joint limits), for the CI
# regression scene host_sim/scenes/ci-short-lwr.yaml. Joints 5-7 stay at 0.
format: tauguard-trajectory-1
robot: lwr4
description: CI regression motion, random quintics on joints 1-4
kind: random_quintic
random_quintic:
  seed: 5
  duration_s: 12
  joints: [1, 2, 3, 4]
  margin_deg: 30
  speed_fraction: 0.4
  min_segment_s: 1.5
