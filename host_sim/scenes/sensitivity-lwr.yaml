# The sensitivity campaign of issue 6 (docs/results/sensitivity.md; toolchain/sensitivity-lwr.sh runs
# it end to end): the evaluation runs. 20 runs of 90 s random quintic motion of joints 1-4,
# each with 15 collisions (ramps and half-sine impulses of 0.1-0.5 s at the centre of mass
# of a random link 2-7, in a random direction), plus 40 collision-free runs of 90 s (one
# hour). The force is drawn log-uniform in [4, 120] N: at the centres of mass of links 2-7,
# in random directions, that gave peak joint torques of 0.06 to 96 N m, 241 of the 300
# within 1-30 N m (the analysis bins by the true recorded peak joint torque, not by the
# force). robot_seed keeps the robot (the model
# error) of sensitivity-lwr-train.yaml, on whose other motion the thresholds are fitted.
format: tauguard-campaign-1
name: sensitivity-lwr
description: issue 6 sensitivity study, evaluation runs (300 collisions, one collision-free hour)
scene: sensitivity-lwr-base.yaml
seed: 1
robot_seed: 1
runs: 20
run_duration_s: 90
collisions_per_run: 15
collision_free_runs: 40
motion: {joints: [1, 2, 3, 4], margin_deg: 30, speed_fraction: 0.4, min_segment_s: 1.5}
collisions:
  kinds: [ramp, impulse]
  links: [2, 3, 4, 5, 6, 7]
  peak_N: [4, 120]
  length_s: [0.1, 0.5]
  first_s: 3
  spacing_s: 5
