# Random rest-to-rest quintics of the UR5e's first four joints (the wrist's last two stay
# at 0), for host_sim/scenes/ur5e-push.yaml.
format: tauguard-trajectory-1
robot: ur5e
description: random quintics on joints 1-4
kind: random_quintic
random_quintic:
  seed: 11
  duration_s: 12
  joints: [1, 2, 3, 4]
  margin_deg: 60
  speed_fraction: 0.15
  min_segment_s: 3
