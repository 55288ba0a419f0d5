# calibration/: host tools that fit the detector's threshold parameters to collision-free
# data and judge trajectories (thesis Chapters 3 to 5; docs/calibration.md).
#   metric/  the trajectory estimation metric EM[q] (eq. 3.28, 3.32): tauguard-em
#   fit/     collision-free logs, their replay through the detector, the fits and the
#            calibration file: tauguard-calibrate (host_sim links its log and file parts)
add_subdirectory(metric)
add_subdirectory(fit)
add_subdirectory(band)  # the model-based band measured: tauguard-band
