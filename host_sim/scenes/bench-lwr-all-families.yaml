# The simulation-speed figure (docs/host-sim.md): the LWR at 1 kHz on 60 s of random quintic
# motion with every threshold family enabled on every joint, no collision. For timing only:
# the velocity-indexed tables are zero until calibrated (issue 6's tool), so the velocity
# families' bands are degenerate and their "false alarms" mean nothing here.
format: tauguard-scene-1
name: bench-lwr-all-families
description: simulation speed, LWR, 1 kHz, all six families on all joints
robot: ../../robots/lwr4.yaml
control_period_s: 0.001
duration_s: 60
seed: 9
model_error: {inertial: 0.05, friction: 0.05}
plant:
  substeps: 1
  motor_inertia_kgm2: [1.0, 1.0, 0.4, 0.4, 0.2, 0.1, 0.1]
  torque_sensor: {bias_Nm: 0.1, noise_Nm: 0.05, hysteresis_Nm: 0.05}
trajectory: ../trajectories/ch4_random_lwr.yaml
controller: {kind: pd, preset: lwr_table5_6}
detector:
  families:
    constant: [1, 2, 3, 4, 5, 6, 7]
    constant_sensor: [1, 2, 3, 4, 5, 6, 7]
    model_based: [1, 2, 3, 4, 5, 6, 7]
    velocity: [1, 2, 3, 4, 5, 6, 7]
    velocity_sensor: [1, 2, 3, 4, 5, 6, 7]
    time_variant: [1, 2, 3, 4, 5, 6, 7]
