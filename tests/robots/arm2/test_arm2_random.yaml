# Random rest-to-rest quintics of both joints of the test arm.
format: tauguard-trajectory-1
robot: test_arm2
description: random quintics, both joints
kind: random_quintic
random_quintic:
  seed: 7
  duration_s: 12
  joints: [1, 2]
  margin_deg: 40
  speed_fraction: 0.4
  min_segment_s: 1.5
