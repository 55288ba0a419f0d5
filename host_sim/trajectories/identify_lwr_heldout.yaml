# Excitation for identification (tauguard-excitation): random quintics, seed 200 the best of 1 by the condition number of the column-scaled regressor (5.6739729068339875).
format: tauguard-trajectory-1
kind: random_quintic
robot: lwr4
random_quintic:
  seed: 200
  duration_s: 120
  joints: [1, 2, 3, 4, 5, 6, 7]
  start_rad: [0, 0, 0, 0, 0, 0, 0]
  margin_rad: 0.174532925199433
  speed_fraction: 0.5
