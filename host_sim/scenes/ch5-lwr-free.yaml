# Collision-free runs of the ch5-lwr experiment for fitting and checking its thresholds
# (the main job, toolchain/run-main.sh): the same robot (robot_seed 1: the same model error
# as ch5-lwr's seed 1), the same Table 5.8 motion, other sensor noise (seed), no pushes.
# The main job runs it with --seed 2 and 3 to fit and --seed 4 to check the fit on a run
# the fit has not seen.
format: tauguard-scene-1
base: ch5-lwr.yaml
name: ch5-lwr-free
description: the ch5-lwr motion and robot without collisions, for calibration (seed = sensor noise only)
seed: 2
robot_seed: 1
collisions: []
detector: {calibration: none}   # the logs do not depend on the thresholds (no reaction)
