// A robot's detector parameters as data (tauguard-detector-1, docs/detector-file.md): what
// the detector is told about its robot besides the generated model, and which files make
// that model. One file per robot in robots/ (`<name>_detector.yaml`) is the robot's entry:
// the build generates its model, its detector binding, its constexpr defaults and its line
// in the registry every host program reads from it (tauguard-gen --detector). A user's robot
// outside the repository is the same file anywhere (cmake: tauguard_add_robot).
//
// Values are SI. What comes from the robot description (the motor-side friction, the joint
// limits behind the monitors) is read from the model's description when the header is
// emitted, so it is stated once.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/formats/calibration/calibration.hpp"

namespace tauguard::detector_file {

inline constexpr const char* kFormat = "tauguard-detector-1";

class DetectorFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A Butterworth low-pass at the detector's rate 1 / sample_time_s (codegen/filters).
struct FilterSpec {
  int order = 0;
  double cutoff_hz = 0;
};

// Coulomb (and viscous) friction of the torque-sensor observer (thesis eq. 4.9), per joint:
// tau_fr,L = C_L+ for qd > deadband, C_L- for qd < -deadband, plus viscous * qd; or, with
// from_description, the description's own friction (for a robot whose friction was
// identified from its joint torque sensors, such as the Panda of Gaz et al. 2019).
struct LinkFriction {
  bool from_description = false;
  std::vector<double> coulomb_plus, coulomb_minus, viscous;
  double deadband_rad_s = 1e-3;
};

struct DetectorFile {
  std::string file;                // as given
  std::vector<std::string> inputs;  // every file read: it, its bases, the description and the
                                    // files it names (a build's dependencies)
  std::string robot;               // the generated model's name (a C++ identifier)
  std::string description;         // the robot description, resolved against the file naming it
  std::string urdf_overrides;      // URDF only
  std::string model_band;          // tauguard-model-band-1: the model-based band's generated part
  std::string identified_parameters;  // optional tauguard-identification-1: the model from a fit
  std::vector<std::string> sources;   // where the values come from
  int dof = 0;                        // the description's joint count

  double sample_time_s = 0;
  FilterSpec velocity_filter, acceleration_filter;
  bool module_velocity = false, module_acceleration = false;  // the joint modules' own estimates
  bool torque_sensors = false;
  std::vector<double> observer_gain;  // K_I per joint, 1/s

  bool motor_friction_from_description = true;  // else none
  double motor_coulomb_deadband_rad_s = 1e-3;
  std::optional<LinkFriction> link_friction;
  bool model_based_uses_sensor = false;  // the tau_L of eq. 3.16: sensor torque, else motor torque

  std::string combination = "any";  // any, named, k_of_n
  std::string named_family;         // combination named
  int k_of_n = 1;                   // combination k_of_n

  double position_margin_rad = 0.035;  // monitors: beyond the joint limits ...
  double torque_factor = 1.5;          // ... times the torque limits
  int stale_cycles = 2;

  std::optional<calibration::VelocityBins> velocity_bins;
  std::map<std::string, std::vector<bool>> enabled;  // family -> per joint
  std::map<std::string, double> contact_ratio;       // family -> ratio in [0, 1)
  std::vector<calibration::JointCalibration> joints;  // the families' values, one per joint
};

// Reads the file (and its `base:` files), loads the robot description it names to check
// every per-joint list against its joint count, and checks every value: errors name the
// file, the line, the field and the value (DetectorFileError).
DetectorFile load_detector_file(const std::string& path);

}  // namespace tauguard::detector_file
