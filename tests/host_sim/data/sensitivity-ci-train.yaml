# A few seconds of the sensitivity study's chain for CI (tests/host_sim/scene.cmake runs
# toolchain/sensitivity-lwr.sh with it): two short collision-free runs of the study's robot.
format: tauguard-campaign-1
name: sensitivity-ci-train
scene: ../../../host_sim/scenes/sensitivity-lwr-base.yaml
seed: 101
robot_seed: 1
runs: 0
run_duration_s: 6
collisions_per_run: 0
collision_free_runs: 2
motion: {joints: [1, 2, 3, 4], margin_deg: 30, speed_fraction: 0.4, min_segment_s: 1.5}
collisions: {links: [2, 3, 4, 5, 6, 7], peak_N: [4, 120], length_s: [0.1, 0.5]}
