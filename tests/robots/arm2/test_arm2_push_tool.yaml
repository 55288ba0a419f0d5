# The test arm's push with a 1 kg gripper held at the flange for this run (the scene's tool:
# in the plant, the controller's model and the detector's payload; the robot is not generated
# again). Made-up numbers: the gripper's centre 5 cm beyond the flange along the forearm.
format: tauguard-scene-1
base: test_arm2_push.yaml
name: test-arm2-push-tool
description: test arm with a 1 kg gripper, random motion, one 60 N push on the forearm at 6 s
tool:
  name: gripper
  mass: 1.0
  com: [0.05, 0, 0]
  inertia_com: {xx: 0.001, yy: 0.002, zz: 0.002, xy: 0, xz: 0, yz: 0}
