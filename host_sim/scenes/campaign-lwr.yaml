# A randomised campaign on the LWR (the sensitivity study of the thesis's Chapters 4 and 5,
# run the way issue 6's calibration will use it): 20 runs of 90 s random quintic motion of
# joints 1-4, each with 15 collisions (ramps and half-sine impulses of 0.1-0.5 s, 3 to 60 N,
# log-uniform, at the centre of mass of a random link 2-7, in a random direction), plus 40
# collision-free runs of 90 s (one hour); one robot (the same model error) throughout.
format: tauguard-campaign-1
name: campaign-lwr
description: randomised collisions and an hour of collision-free motion on the LWR
scene: ci-short-lwr.yaml
seed: 1
runs: 20
run_duration_s: 90
collisions_per_run: 15
collision_free_runs: 40
motion: {joints: [1, 2, 3, 4], margin_deg: 30, speed_fraction: 0.4, min_segment_s: 1.5}
collisions:
  kinds: [ramp, impulse]
  links: [2, 3, 4, 5, 6, 7]
  peak_N: [3, 60]
  length_s: [0.1, 0.5]
  first_s: 3
  spacing_s: 5
