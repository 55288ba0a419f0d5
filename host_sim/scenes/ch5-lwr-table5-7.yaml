# The ch5-lwr experiment with the thesis's published thresholds instead of fitted ones:
# Table 5.7's alpha, gamma, C and beta (the robot's defaults,
# robots/lwr4_detector.yaml), which were fitted on the real robot's residual, not on this plant's. On this
# plant they are too narrow on joint 2 for the time-variant family (docs/host-sim.md,
# "ch5-lwr"); ch5-lwr.yaml has the thresholds fitted to this plant.
format: tauguard-scene-1
base: ch5-lwr.yaml
name: ch5-lwr-table5-7
description: Table 5.8 trajectory, 10 pushes on link 2, Table 5.7's published thresholds, uncalibrated
detector: {calibration: none}
