# Collision-free motion of the sensitivity study's robot (sensitivity-lwr.yaml: the same base
# scene, robot_seed and motion settings) for fitting and validating its thresholds
# (toolchain/sensitivity-lwr.sh): 10 runs of 90 s (15 minutes) with seed 101, the training
# logs. The validation (sensitivity-lwr-validate.yaml, seed 102) and the evaluation (seed 1)
# have other motion and noise, so neither was seen by the fit (the overfitting guard).
format: tauguard-campaign-1
name: sensitivity-lwr-train
description: issue 6 sensitivity study, collision-free training runs
scene: sensitivity-lwr-base.yaml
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
