# Collision-free validation motion of the sensitivity study's robot (sensitivity-lwr.yaml:
# the same base scene, robot_seed and motion settings; toolchain/sensitivity-lwr.sh): 20
# runs of 90 s (30 minutes) with seed 102, neither the training seed (101) nor the
# evaluation's (1). tauguard-calibrate chooses each family's margin on these logs: the
# smallest at which no cycle is outside the family's band.
format: tauguard-campaign-1
name: sensitivity-lwr-validate
description: issue 6 sensitivity study, collision-free validation runs (margins)
scene: sensitivity-lwr-base.yaml
seed: 102
robot_seed: 1
runs: 0
run_duration_s: 90
collisions_per_run: 0
collision_free_runs: 20
motion: {joints: [1, 2, 3, 4], margin_deg: 30, speed_fraction: 0.4, min_segment_s: 1.5}
collisions:
  kinds: [ramp, impulse]
  links: [2, 3, 4, 5, 6, 7]
  peak_N: [4, 120]
  length_s: [0.1, 0.5]
