# calibration/metric/: the trajectory estimation metric EM[q] of the thesis's eq. 3.28 and
# 3.32 (docs/calibration-metric.md); the tauguard-em program is
# apps/tauguard-em/.
add_library(tauguard_cal_metric STATIC metric_integrand.cpp time_weight.cpp estimation_metric.cpp)
# tauguard_codegen: the derived model (evaluated by its expression-graph interpreter, so any
# robot description works); formats: robot descriptions, band files, trajectories.
target_link_libraries(tauguard_cal_metric PUBLIC tauguard_include_root tauguard_codegen tauguard_trajectory Eigen3::Eigen)
