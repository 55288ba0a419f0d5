# Excitation for identification (tauguard-excitation): random quintics, seed 101 the best of 3 by the condition number of the column-scaled regressor (4.6896208386949105).
format: tauguard-trajectory-1
kind: random_quintic
robot: lwr4
random_quintic:
  seed: 101
  duration_s: 1800
  joints: [1, 2, 3, 4, 5, 6, 7]
  start_rad: [0, 0, 0, 0, 0, 0, 0]
  margin_rad: 0.174532925199433
  speed_fraction: 0.5
