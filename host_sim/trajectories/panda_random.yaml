# Random rest-to-rest quintics of the Panda's joints 1-4 (the wrist's 5-7 stay at their
# start), for host_sim/scenes/panda-push.yaml.
format: tauguard-trajectory-1
robot: panda
description: random quintics on joints 1-4
kind: random_quintic
random_quintic:
  seed: 13
  duration_s: 12
  joints: [1, 2, 3, 4]
  start_deg: [0, 0, 0, -90, 0, 90, 45]   # the wrist of Franka's "ready" pose; joint 4 has no 0 in its range
  margin_deg: 20
  speed_fraction: 0.3
  min_segment_s: 2
