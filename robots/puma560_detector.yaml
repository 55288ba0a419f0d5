# The detector's default parameters for the PUMA 560 (robot 'puma560') after the thesis's
# Chapter 5 simulation: K_I = 20, the time-variant thresholds (eq. 5.33) with Table 5.3 and
# the constant thresholds of section 5.4.1 on joints 1-3 (the thesis evaluates those only:
# no wrist friction data), the friction of robots/puma560.yaml (LuGre on joints 1-3,
# ASSUMED parameters, see that file). Format: docs/detector-file.md.
format: tauguard-detector-1
robot: puma560
description: puma560.yaml
model_band: puma560_model_band.yaml
sources:
  - "Sotoudehnejad 2013 (thesis): Table 5.3 (alpha, gamma, eps_fr), section 5.4.1 (beta), Chapter 5 (K_I = 20)"
  - "robots/puma560.yaml: the friction (LuGre on joints 1-3, Coulomb and viscous on 4-6) and the joint limits behind the monitors"
sample_time_s: 0.001            # ASSUMED: the thesis does not state the simulation's step
state_estimate:
  velocity_filter: {butterworth_order: 5, cutoff_hz: 20}
  acceleration_filter: {butterworth_order: 5, cutoff_hz: 20}
torque_sensors: false
observer_gain: [20, 20, 20, 20, 20, 20]
motor_friction: {from: description, coulomb_deadband_rad_s: 0.01}
decision: {combination: any}
monitors: {position_margin_rad: 0.035, torque_factor: 1.5, stale_cycles: 2}
enabled:
  constant: [1, 2, 3]
  time_variant: [1, 2, 3]
# The model-based constant is ASSUMED 1 N m (the family is disabled by default).
joints:
  - joint: 1
    constant: {beta: 0.95}
    model_based: {constant: 1}
    time_variant: {alpha: 0.2212, gamma: -0.0456, eps_fr: -1.74}
  - joint: 2
    constant: {beta: 2.6}
    model_based: {constant: 1}
    time_variant: {alpha: 0.3653, gamma: -0.036, eps_fr: 1.98}
  - joint: 3
    constant: {beta: 0.45}
    model_based: {constant: 1}
    time_variant: {alpha: 0.2311, gamma: -0.078, eps_fr: 0.29}
  - joint: 4
    model_based: {constant: 1}
  - joint: 5
    model_based: {constant: 1}
  - joint: 6
    model_based: {constant: 1}
