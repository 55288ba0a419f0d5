# formats/: the host layer that owns every file format the programs share, each read and
# written in one place (docs/layout.md): robot descriptions, logs, calibrations,
# trajectories, the MCU replay recordings. It depends on firmware/ only (for the detector's
# Parameters a calibration applies to), and every folder above it may use it.

# common/: number formatting for messages and files, Eigen vector names, and the YAML field
# reader every YAML format uses, whose errors name file, line, field and value.
add_library(tauguard_formats_common STATIC common/yaml_field.cpp)
target_link_libraries(tauguard_formats_common PUBLIC tauguard_include_root Eigen3::Eigen yaml-cpp)

# robot/: robot descriptions (tauguard YAML DH), identified parameter files, model band
# files. URDF apart
# (tauguard_robot_urdf, urdfdom), so that a program reading YAML descriptions only (the FRI
# shim) does not link urdfdom.
add_library(tauguard_robot STATIC robot/description.cpp robot/load_yaml.cpp robot/save_yaml.cpp robot/friction_fields.cpp
            robot/rigid_body_fields.cpp robot/payload.cpp robot/model_band.cpp
            robot/identified_parameters.cpp)
target_link_libraries(tauguard_robot PUBLIC tauguard_include_root tauguard_formats_common Eigen3::Eigen yaml-cpp
                      tauguard_fixed)  # payload.hpp: the detector's Parameters::payload
add_library(tauguard_robot_urdf STATIC robot/load_urdf.cpp robot/load.cpp)
target_link_libraries(tauguard_robot_urdf PUBLIC tauguard_robot PRIVATE PkgConfig::URDFDOM)

# log/: tauguard-log-1, what the detector's Input received each cycle (standard library only:
# host_sim and the FRI shim write it, calibration and identification read it).
add_library(tauguard_log STATIC log/log_format.cpp log/log_writer.cpp log/log_reader.cpp)
target_link_libraries(tauguard_log PUBLIC tauguard_include_root)

# calibration/: tauguard-calibration-1, applying it to the detector's Parameters<N> (header
# only: firmware/detector/parameters.hpp, no model library), and the C++ header emitted from it.
add_library(tauguard_calibration_file STATIC calibration/calibration_yaml.cpp calibration/family_sections.cpp calibration/joint_calibration.cpp
            calibration/emit_header.cpp calibration/sha256.cpp)
target_link_libraries(tauguard_calibration_file PUBLIC tauguard_include_root tauguard_fixed tauguard_formats_common yaml-cpp
                      PRIVATE PkgConfig::LIBCRYPTO)

# trajectory/: tauguard-trajectory-1 and the trajectory kinds it builds (via points, random
# quintics, sweeps, Fourier series), with the check against a robot's limits.
add_library(tauguard_trajectory STATIC
  trajectory/quintic.cpp trajectory/via_points.cpp trajectory/random_quintic.cpp trajectory/sweep.cpp
  trajectory/fourier.cpp trajectory/limit_check.cpp trajectory/trajectory_file.cpp)
target_link_libraries(tauguard_trajectory PUBLIC tauguard_robot tauguard_formats_common Eigen3::Eigen PRIVATE yaml-cpp)

# replay/: the MCU replay recordings (the image reads them, the host tools write, compare
# and count them; docs/mcu.md). replay_format.hpp is freestanding: the image includes it.
add_library(tauguard_replay_file STATIC replay/replay_file.cpp replay/output_fields.cpp)
target_link_libraries(tauguard_replay_file PUBLIC tauguard_include_root tauguard_detector)

# detector/: tauguard-detector-1, a robot's detector parameters as data and its entry in the
# build (tauguard-gen --detector turns it into the binding, the defaults and the registry
# line). It loads the description it names (URDF too) to check every per-joint list.
add_library(tauguard_detector_file STATIC detector/detector_file.cpp)
target_link_libraries(tauguard_detector_file PUBLIC tauguard_calibration_file tauguard_robot_urdf)
