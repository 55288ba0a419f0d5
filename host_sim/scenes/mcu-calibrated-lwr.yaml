# The scene of the calibrated firmware image (docs/mcu.md, "Calibration in flash"): the LWR
# of host_sim/scenes/identified-lwr-base.yaml (no model error, Table 2.3 link friction,
# torque sensors with bias, noise and hysteresis, 1 kHz), with exactly the configuration
# that tauguard-replay-calibrated holds in flash: the LWR's defaults, the calibration
# robots/calibrations/lwr4.yaml, and its five families on all seven joints
# (toolchain/replay/calibrated_config.hpp says the same). tauguard-mcu-record turns it into
# the recording the image replays; the image refuses a recording whose Config differs from
# its own by a byte. The CI's random motion (ci_random_lwr.yaml) with two pushes.
format: tauguard-scene-1
name: mcu-calibrated-lwr
description: the calibrated image's configuration on the host, 10 s with two pushes
robot: ../../robots/lwr4.yaml
control_period_s: 0.001
duration_s: 10
seed: 7
plant:
  substeps: 1
  motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]
  encoder_counts_per_rev: 1048576
  torque_sensor: {bias_Nm: 0.1, noise_Nm: 0.05, hysteresis_Nm: 0.05}
  link_coulomb_Nm: [0.9661, 0.4561, 0.9952, 0.8136, 0.2805, 0.1313, 0.1865]
trajectory: ../trajectories/ci_random_lwr.yaml
controller: {kind: pd, preset: lwr_table5_6}
detector:
  calibration: ../../robots/calibrations/lwr4.yaml
  families:
    constant: [1, 2, 3, 4, 5, 6, 7]
    constant_sensor: [1, 2, 3, 4, 5, 6, 7]
    time_variant: [1, 2, 3, 4, 5, 6, 7]
    velocity: [1, 2, 3, 4, 5, 6, 7]
    velocity_sensor: [1, 2, 3, 4, 5, 6, 7]
reaction: none
collisions:
  - {kind: ramp, link: 4, point_m: [0, -0.2, 0], direction: [1, 0, 0], peak_N: 25, rise_s: 0.1, hold_s: 0.2, fall_s: 0.1, start_s: 4.0}
  - {kind: impulse, link: 6, point_m: [0, 0, 0.05], direction: [0, 1, 0], peak_N: 40, duration_s: 0.15, start_s: 7.5}
