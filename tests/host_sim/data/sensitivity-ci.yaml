# The evaluation side of the CI chain (see sensitivity-ci-train.yaml): two runs with large
# collisions and one collision-free run, the study's robot, another seed.
format: tauguard-campaign-1
name: sensitivity-ci
scene: ../../../host_sim/scenes/sensitivity-lwr-base.yaml
seed: 1
robot_seed: 1
runs: 2
run_duration_s: 9
collisions_per_run: 2
collision_free_runs: 1
motion: {joints: [1, 2, 3, 4], margin_deg: 30, speed_fraction: 0.4, min_segment_s: 1.5}
collisions: {kinds: [ramp], links: [2, 4], peak_N: [60, 120], length_s: [0.3, 0.4], first_s: 2, spacing_s: 3}
