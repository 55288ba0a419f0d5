# calibration/metric/: the trajectory estimation metric EM[q] of the thesis's eq. 3.28 and
# 3.32 (docs/calibration.md, "The trajectory estimation metric") and the tauguard-em program.
add_library(tauguard_cal_metric STATIC
  metric_integrand.cpp time_weight.cpp estimation_metric.cpp em_options.cpp em_command.cpp)
target_include_directories(tauguard_cal_metric PUBLIC ${PROJECT_SOURCE_DIR}/calibration)
# tauguard_codegen: robot descriptions, band files and the derived model (evaluated by its
# expression-graph interpreter, so any robot description works); tauguard_sim_motion: the
# trajectory files.
target_link_libraries(tauguard_cal_metric PUBLIC tauguard_codegen tauguard_sim_motion Eigen3::Eigen)

add_executable(tauguard-em tauguard_em.cpp)
target_link_libraries(tauguard-em PRIVATE tauguard_cal_metric)
