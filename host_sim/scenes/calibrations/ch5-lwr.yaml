# tauguard-calibrate's fit of the detector's thresholds to collision-free logs;
# docs/calibration.md describes every field. Absent values were not fitted.
format: tauguard-calibration-1
robot: lwr4
control_period_s: 0.003
observer_gain: [20, 20, 20, 20, 20, 20, 20]
margin: 0.1
sources:
  - {file: "free-seed2.csv", sha256: 4c354b057afbc118dcf0c2f081f73406e9d29be6840b86d344038aad7dae3209, rows: 53667}
  - {file: "free-seed3.csv", sha256: 20731185024684de2532ae60c379ce6ae0c13cceb3882b0d25114964d424c0c6, rows: 53667}
evaluation:
  - {file: "free-seed4.csv", sha256: ea7a3e83ece2749f9f0a97c058d82a7da8b40a22487f93d1c64778b9df59d766, rows: 53667}
notes: []
checks:
  - {logs: training, joint: 1, family: constant, peak_over_band: 0.9090909090909091, cycles_outside: 0, cycles: 107334}
  - {logs: training, joint: 1, family: time_variant, peak_over_band: 0.909090909090909, cycles_outside: 0, cycles: 107334}
  - {logs: training, joint: 2, family: constant, peak_over_band: 0.909090909090909, cycles_outside: 0, cycles: 107334}
  - {logs: training, joint: 2, family: time_variant, peak_over_band: 0.909090909090909, cycles_outside: 0, cycles: 107334}
  - {logs: training, joint: 3, family: constant, peak_over_band: 0.9090909090909091, cycles_outside: 0, cycles: 107334}
  - {logs: training, joint: 3, family: time_variant, peak_over_band: 0.9090909090909091, cycles_outside: 0, cycles: 107334}
  - {logs: evaluation, joint: 1, family: constant, peak_over_band: 0.9090909090909091, cycles_outside: 0, cycles: 53667}
  - {logs: evaluation, joint: 1, family: time_variant, peak_over_band: 0.909090909090909, cycles_outside: 0, cycles: 53667}
  - {logs: evaluation, joint: 2, family: constant, peak_over_band: 0.909090909090909, cycles_outside: 0, cycles: 53667}
  - {logs: evaluation, joint: 2, family: time_variant, peak_over_band: 0.909090909090909, cycles_outside: 0, cycles: 53667}
  - {logs: evaluation, joint: 3, family: constant, peak_over_band: 0.9090909090909091, cycles_outside: 0, cycles: 53667}
  - {logs: evaluation, joint: 3, family: time_variant, peak_over_band: 0.9090909090909091, cycles_outside: 0, cycles: 53667}
joints:
  - joint: 1
    constant: {beta: 1.534363623451554}
    time_variant: {variant: lwr, alpha: 0.961109567706465, gamma: -0.24647425301604134, C: 0.8945316463561792}
  - joint: 2
    constant: {beta: 2.6110996453037782}
    time_variant: {variant: lwr, alpha: 0.5893498017154183, gamma: -0.03987682250821599, C: 0.39527617513218455}
  - joint: 3
    constant: {beta: 1.2774451630180028}
    time_variant: {variant: lwr, alpha: 0.9368551517285377, gamma: 0.20024400749004703, C: 0.8299035375695736}
  - joint: 4
  - joint: 5
  - joint: 6
  - joint: 7
