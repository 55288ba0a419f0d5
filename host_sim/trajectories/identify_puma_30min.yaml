# Excitation for identification (tauguard-excitation): random quintics, seed 100 the best of 3 by the condition number of the column-scaled regressor (5.5867527470567104).
format: tauguard-trajectory-1
kind: random_quintic
robot: puma560
random_quintic:
  seed: 100
  duration_s: 1800
  joints: [1, 2, 3, 4, 5, 6]
  start_rad: [0, 1.5707963267948966, -1.5707963267948966, 0.52359877559829893, 0, 0]
  margin_rad: 0.174532925199433
  speed_fraction: 0.5
