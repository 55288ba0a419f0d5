// A calibration: the fitted threshold parameters of one robot, per joint and family, with
// the logs they came from. Stored as a tauguard-calibration-1 YAML file
// (docs/calibration.md), read back by scenes and by tauguard-calibrate --emit-header.
// Values that are absent were not fitted (e.g. a joint that never moved): applying the
// calibration leaves the robot's defaults there.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tauguard::calibration {

inline constexpr const char* kCalibrationFormat = "tauguard-calibration-1";

class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One family's fitted values on one joint, by the names of the family's description
// (firmware/detector/families/: its kParams): numbers for its signal and coefficient
// parameters, choices for its two-variant ones, and the velocity-indexed table of a family
// that has one (one entry per bin of the calibration's layout, Calibration::velocity_bins).
// What is absent was not fitted: applying the calibration leaves the robot's defaults there.
struct FamilyCalibration {
  struct Table {
    std::vector<double> model_error;  // tau_fme(qd) on r, tau_sfe(qd) on r_s, N m
    std::vector<double> lower, upper; // L(qd), U(qd), N m
  };
  std::map<std::string, double> numbers;
  std::map<std::string, bool> choices;
  std::optional<Table> table;
  bool empty() const { return numbers.empty() && choices.empty() && !table; }
};

// The bins the velocity tables refer to (detector Parameters::velocity_bin_width, _bins).
struct VelocityBins {
  double width = 0;  // rad/s
  int count = 0;     // odd, bin count / 2 is qd = 0
};

// One joint's fitted values, family by family. The accessors take a family's and a
// parameter's names as its description gives them and refuse (std::invalid_argument) names
// no description has, so that a misspelt name fails where it is written.
struct JointCalibration {
  std::map<std::string, FamilyCalibration> families;  // by family name, absent ones not fitted

  std::optional<double> number(const std::string& family, const std::string& parameter) const;
  std::optional<bool> choice(const std::string& family, const std::string& parameter) const;
  const FamilyCalibration::Table* table(const std::string& family) const;
  void set_number(const std::string& family, const std::string& parameter, double value);
  void set_choice(const std::string& family, const std::string& parameter, bool value);
  void set_table(const std::string& family, FamilyCalibration::Table table);
  bool has(const std::string& family) const;
};

struct SourceLog {
  std::string file;    // as given to tauguard-calibrate
  std::string sha256;  // of the file's bytes
  long rows = 0;
};

// How the logs sit in the fitted bands, replayed with the calibration in force: one record
// per set of logs (training, evaluation), joint and family, over all the set's logs.
struct BandCheckRecord {
  std::string logs;        // "training" or "evaluation"
  int joint = 0;           // 1-based
  std::string family;      // constant, constant_sensor, model_based, velocity, velocity_sensor, time_variant
  double peak_over_band = 0;  // max |residual - centre| / half-width: above 1 is outside
  long cycles_outside = 0;    // cycles outside the band (the detector's crossing rule)
  long cycles = 0;
};

struct Calibration {
  std::string robot;
  double control_period_s = 0;      // the fits hold for this sample time ...
  std::vector<double> observer_gain;  // ... and these K_I only (thesis section 5.3.3)
  double margin = 0;                // the fraction added to the covering beta and alpha
  std::optional<VelocityBins> velocity_bins;  // required when any joint has velocity tables
  std::vector<SourceLog> sources;     // the training logs
  std::vector<SourceLog> evaluation;  // the evaluation logs (--eval): checked, not fitted on
  std::vector<BandCheckRecord> checks;  // both sets' band checks (empty in older files)
  std::vector<JointCalibration> joints;  // one per joint of the robot
  std::vector<std::string> notes;        // warnings of the fit, kept with the result
};

// YAML text of a calibration, and the file read back (errors name the file, line, field).
std::string calibration_yaml(const Calibration& c);
void save_calibration(const std::string& path, const Calibration& c);
Calibration load_calibration(const std::string& path);

}  // namespace tauguard::calibration
