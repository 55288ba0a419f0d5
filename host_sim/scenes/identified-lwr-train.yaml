# Collision-free training motion for issue 9's detection campaign (identified-lwr.yaml: the
# same base scene and motion settings; toolchain/validate-identification.sh): 10 runs of
# 90 s with seed 101, logged and fitted by tauguard-calibrate, once with each detector model.
format: tauguard-campaign-1
name: identified-lwr-train
description: issue 9 detection campaign, collision-free training runs
scene: identified-lwr-base.yaml
seed: 101
robot_seed: 1
runs: 0
run_duration_s: 90
collisions_per_run: 0
collision_free_runs: 10
motion: {joints: [1, 2, 3, 4], margin_deg: 30, speed_fraction: 0.4, min_segment_s: 1.5}
collisions:
  kinds: [ramp, impulse]
  links: [2, 3, 4, 5, 6, 7]
  peak_N: [4, 120]
  length_s: [0.1, 0.5]
  first_s: 3
  spacing_s: 5
