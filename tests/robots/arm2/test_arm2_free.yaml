# The test arm collision-free, for its calibration log.
format: tauguard-scene-1
name: test-arm2-free
description: test arm, random motion, no collision
robot: test_arm2.yaml
control_period_s: 0.001
duration_s: 10
seed: 3
model_error: {inertial: 0.02, friction: 0.02}
plant:
  torque_sensor: {bias_Nm: 0.02, noise_Nm: 0.01, hysteresis_Nm: 0.01}
trajectory: test_arm2_random.yaml
controller: {kind: pd, P: [400, 200], D: [40, 20], gravity_compensation: true, friction_compensation: true}
detector:
  families: {constant: [1, 2], constant_sensor: [1, 2]}
