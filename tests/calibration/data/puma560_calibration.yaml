# A fixed calibration for test_calibration_file: the header emitted from it must apply the
# same values as the file does when read at run time. Values with long expansions check
# that no digit is lost; joint 2 leaves gamma and eps_fr out (the defaults stay); joint 3
# switches to the eq. 5.39 variant; joint 2 has a model-based band constant; joints 4-6 are
# not calibrated.
format: tauguard-calibration-1
robot: puma560
control_period_s: 0.001
observer_gain: [20, 20, 20, 20, 20, 20]
margin: 0.1
sources:
  - {file: "train.csv", sha256: 0000000000000000000000000000000000000000000000000000000000000000, rows: 21000}
notes:
  - "joint 2: a note"
joints:
  - joint: 1
    constant: {beta: 4.333333333333333}
    time_variant: {variant: eps_fr, alpha: 1.0000000000000002, gamma: -0.045600000000000002, eps_fr: -1.7399999999999999}
  - joint: 2
    constant: {beta: 2.6}
    time_variant: {alpha: 0.36530000000000001}
    model_based: {constant: 0.70000000000000007}
  - joint: 3
    constant: {beta: 1e-3}
    time_variant: {variant: lwr, alpha: 0.2311, gamma: 3.0e-20, C: 0.1}
  - joint: 4
  - joint: 5
  - joint: 6
