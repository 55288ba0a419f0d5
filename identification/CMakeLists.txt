# identification/: base parameters and friction of a robot from its data (thesis Chapter 2;
# docs/identification.md). One library for the estimation and the data preparation, the
# tauguard-identify and tauguard-excitation commands on top.
add_library(tauguard_identification STATIC
  model/robot_model.cpp
  regression/column_layout.cpp regression/regression_accumulator.cpp regression/accumulate_samples.cpp
  estimation/identifiability.cpp estimation/relative_weights.cpp estimation/least_squares_fit.cpp
  estimation/elimination.cpp estimation/meta_analysis.cpp
  data/zero_phase_filter.cpp data/differentiation.cpp data/log_samples.cpp
  mass_gravity/mass_gravity_regression.cpp
  friction/friction_points.cpp friction/friction_fits.cpp
  output/table_report.cpp output/parameter_file.cpp)
target_include_directories(tauguard_identification PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# tauguard_cal_fit brings calibration's StreamingLeastSquares and the log reader;
# tauguard_models_double the generated Y_b, M and g of every shipped robot; tauguard_filters
# the Butterworth design of the zero-phase filter.
target_link_libraries(tauguard_identification PUBLIC tauguard_cal_fit tauguard_models_double tauguard_filters
                      Eigen3::Eigen yaml-cpp)

add_executable(tauguard-identify tools/tauguard_identify.cpp tools/identify_options.cpp)
target_link_libraries(tauguard-identify PRIVATE tauguard_identification)

# Excitation trajectories through host_sim's motion library (which links the robot
# description of codegen/): a library of its own so that the estimation does not depend on it.
# NLopt (Debian libnlopt-cxx-dev) optimises the Fourier series' coefficients.
add_library(tauguard_identification_excitation STATIC excitation/excitation_quality.cpp excitation/quintic_excitation.cpp
            excitation/fourier_excitation.cpp)
target_link_libraries(tauguard_identification_excitation PUBLIC tauguard_identification tauguard_sim_motion
                      PRIVATE NLopt::nlopt)

add_executable(tauguard-excitation tools/tauguard_excitation.cpp)
target_link_libraries(tauguard-excitation PRIVATE tauguard_identification_excitation)

# Friction from constant-velocity sweeps (Tables 2.2, 2.3): the friction/ library as a command.
add_executable(tauguard-friction tools/tauguard_friction.cpp)
target_link_libraries(tauguard-friction PRIVATE tauguard_identification)

# The validation against the truth of simulated data (docs/identification.md, "Validation").
add_executable(tauguard-identify-validate tools/tauguard_identify_validate.cpp)
# tauguard_codegen: the robot description (its friction, LuGre included, is the truth) and
# the parameter file reader (robot/identified_parameters).
target_link_libraries(tauguard-identify-validate PRIVATE tauguard_identification tauguard_codegen)
