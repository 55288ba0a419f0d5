# Acceleration limits for robots/lwr4.urdf (URDF has none); the same assumed 10 rad/s^2
# design bound as robots/lwr4.yaml, and its Coulomb friction (thesis Table 2.2).
format: tauguard-urdf-overrides-1
joints:
  - {name: A1, acceleration_rad_s2: 10, coulomb_pos: 0.2508, coulomb_neg: -0.2591, viscous: 0}
  - {name: A2, acceleration_rad_s2: 10, coulomb_pos: 0.4902, coulomb_neg: -0.4939, viscous: 0}
  - {name: E1, acceleration_rad_s2: 10, coulomb_pos: 0.3609, coulomb_neg: -0.3717, viscous: 0}
  - {name: A3, acceleration_rad_s2: 10, coulomb_pos: 0.3491, coulomb_neg: -0.3581, viscous: 0}
  - {name: A4, acceleration_rad_s2: 10, coulomb_pos: 0.2945, coulomb_neg: -0.3034, viscous: 0}
  - {name: A5, acceleration_rad_s2: 10, coulomb_pos: 1.1474, coulomb_neg: -1.1174, viscous: 0}
  - {name: A6, acceleration_rad_s2: 10, coulomb_pos: 0.2954, coulomb_neg: -0.2961, viscous: 0}
