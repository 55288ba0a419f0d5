# Random quintic motion of the LWR's joints 1-4 for the evaluation run of the Chapter 4
# calibration (host_sim/scenes/ch4-lwr-free-eval.yaml, toolchain/calibrate-ch4-lwr.sh): the
# same kind, region and speeds as ch4_random_lwr.yaml, other set points (another seed) and
# half as long, chosen before any fit. Joints 5-7 stay at 0.
format: tauguard-trajectory-1
robot: lwr4
description: Chapter 4 random quintic motion, joints 1-4, evaluation set points
kind: random_quintic
random_quintic:
  seed: 41
  duration_s: 100
  joints: [1, 2, 3, 4]
  margin_deg: 25
  speed_fraction: 0.4
  min_segment_s: 2
