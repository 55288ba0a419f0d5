# identification/: base parameters and friction of a robot from its data (thesis Chapter 2;
# docs/identification.md). One library for the estimation and the data preparation; the
# programs on top are apps/tauguard-identify, -excitation, -friction and -identify-validate.
add_library(tauguard_identification STATIC
  model/robot_model.cpp
  regression/column_layout.cpp regression/regression_accumulator.cpp regression/accumulate_samples.cpp
  estimation/identifiability.cpp estimation/relative_weights.cpp estimation/least_squares_fit.cpp
  estimation/elimination.cpp estimation/meta_analysis.cpp
  data/zero_phase_filter.cpp data/differentiation.cpp data/log_samples.cpp
  mass_gravity/mass_gravity_regression.cpp
  friction/friction_points.cpp friction/friction_fits.cpp
  output/table_report.cpp output/parameter_file.cpp)
target_link_libraries(tauguard_identification PUBLIC tauguard_include_root)
# tauguard_cal_fit brings calibration's StreamingLeastSquares and the log reader;
# tauguard_models_double the generated Y_b, M and g of every shipped robot; tauguard_filters
# the Butterworth design of the zero-phase filter.
target_link_libraries(tauguard_identification PUBLIC tauguard_cal_fit tauguard_models_double tauguard_filters
                      tauguard_robot Eigen3::Eigen yaml-cpp)

# Excitation trajectories (formats/trajectory/): a library of its own so that the estimation
# does not depend on them.
# NLopt (Debian libnlopt-cxx-dev) optimises the Fourier series' coefficients.
add_library(tauguard_identification_excitation STATIC excitation/excitation_quality.cpp excitation/quintic_excitation.cpp
            excitation/fourier_excitation.cpp)
target_link_libraries(tauguard_identification_excitation PUBLIC tauguard_identification tauguard_trajectory
                      PRIVATE NLopt::nlopt)
