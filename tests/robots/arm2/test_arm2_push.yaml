# The test arm pushed once, hard, on its forearm.
format: tauguard-scene-1
base: test_arm2_free.yaml
name: test-arm2-push
description: test arm, random motion, one 60 N push on the forearm at 6 s
collisions:
  - {kind: ramp, link: 2, point_m: [-0.1, 0, 0], direction: [0, 1, 0], peak_N: 60, rise_s: 0.05, hold_s: 0.3, fall_s: 0.05, start_s: 6}
