# A hand-written tauguard-calibration-1 file with velocity-based tables on a small layout
# (9 bins of 0.06 rad/s) for the header test in test_calibration_velocity_file.cpp. The
# values are arbitrary but distinct, including ones that do not print short (0.1 + 0.2).
format: tauguard-calibration-1
robot: lwr4
control_period_s: 0.001
observer_gain: [20, 20, 20, 20, 20, 20, 20]
margin: 0.1
velocity_bins: {width_rad_s: 0.06, count: 9}
sources: []
notes: ["joint 2: velocity tables: 3 of 9 bins have >= 100 samples"]
joints:
  - joint: 1
    constant: {beta: 1.25}
    velocity:
      gamma: 0.0021
      model_error: [-0.9, -0.8, -0.7, -0.6, 0.30000000000000004, 0.6, 0.7, 0.8, 0.9]
      lower: [-1.5, -1.4, -1.3, -1.2, -1.1, -1.2, -1.3, -1.4, -1.5]
      upper: [1.5, 1.4, 1.3, 1.2, 1.1, 1.2, 1.3, 1.4, 1.5]
    velocity_sensor:
      gamma: -0.0054
      model_error: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
      lower: [-0.5, -0.5, -0.5, -0.5, -0.25, -0.5, -0.5, -0.5, -0.5]
      upper: [0.5, 0.5, 0.5, 0.5, 0.75, 0.5, 0.5, 0.5, 0.5]
  - joint: 2
    velocity:
      gamma: 5.06e-4
  - joint: 3
  - joint: 4
    velocity_sensor:
      model_error: [1, 1, 1, 2, 2, 2, 3, 3, 3]
      lower: [-1, -1, -1, -1, -1, -1, -1, -1, -1]
      upper: [1, 1, 1, 1, 1, 1, 1, 1, 1]
  - joint: 5
  - joint: 6
  - joint: 7
