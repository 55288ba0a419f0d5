# Issue 9's detection campaign (docs/identification.md, "Detection with the identified
# model"; toolchain/validate-identification.sh): the sensitivity study's evaluation
# (sensitivity-lwr.yaml) at half its size, 10 runs of 90 s with 15 collisions each and 20
# collision-free runs of 90 s, on the identification's truth. Run once with the true model
# in the detector and once with the identified one, each with its own calibration.
format: tauguard-campaign-1
name: identified-lwr
description: "issue 9 detection campaign, 150 collisions and 30 collision-free minutes"
scene: identified-lwr-base.yaml
seed: 1
robot_seed: 1
runs: 10
run_duration_s: 90
collisions_per_run: 15
collision_free_runs: 20
motion: {joints: [1, 2, 3, 4], margin_deg: 30, speed_fraction: 0.4, min_segment_s: 1.5}
collisions:
  kinds: [ramp, impulse]
  links: [2, 3, 4, 5, 6, 7]
  peak_N: [4, 120]
  length_s: [0.1, 0.5]
  first_s: 3
  spacing_s: 5
