# Collision-free validation motion for issue 9's detection campaign (seed 102, 10 runs of
# 90 s): tauguard-calibrate chooses each family's margin on these logs, as in the
# sensitivity study (toolchain/sensitivity-lwr.sh).
format: tauguard-campaign-1
name: identified-lwr-validate
description: issue 9 detection campaign, collision-free validation runs (margins)
scene: identified-lwr-base.yaml
seed: 102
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
