# The detector of the test arm with large rotors (test_arm2_rotor.yaml): test_arm2's own
# parameters (test_arm2_detector.yaml) over its model.
format: tauguard-detector-1
base: test_arm2_detector.yaml
robot: test_arm2_rotor
description: test_arm2_rotor.yaml
model_band: test_arm2_rotor_model_band.yaml
