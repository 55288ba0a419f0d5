// The identification's result (tauguard-identification-1, written by tauguard-identify;
// docs/identification.md describes every field): the estimated base parameters with their
// standard errors and bounds, the friction per joint when the fit had friction columns,
// eq. 2.12's elasticity when it had those, the fit's statistics and the logs. One reader and
// one writer; the generator turns a file into the detector's model
// (codegen/dynamics/identified_model.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace tauguard::robot {

struct IdentifiedParameter {
  std::string name;  // as in the model's base parameter list, e.g. "ZZ1R"
  double value = 0;
  double standard_error = 0;
  double bound = 0;  // the file's bound on the error (k standard errors, see the format)
  bool significant = true;
};

// How the parameters were estimated (the file's fit: section).
struct IdentifiedFit {
  std::string method;  // relative_weight_elimination | least_squares
  long equations = 0;  // rows of the last iteration
  int iterations = 0;
  double t_threshold = 0, weight_threshold_percent = 0;
  double residual_sigma = 0, r_squared = 0, condition_number = 0;
  double confidence_sigmas = 0;  // k of the bounds
};

struct IdentifiedFriction {
  // N m, N m s/rad; each with its bound, like a base parameter (name empty).
  std::optional<IdentifiedParameter> coulomb_positive, coulomb_negative, viscous;
  bool any() const { return coulomb_positive || coulomb_negative || viscous; }
};

struct IdentifiedParameters {
  std::string file;    // as given to the loader, for messages
  std::string robot;   // the model the fit was made for
  std::vector<std::string> sources;  // the logs
  std::string torque;  // sensor | commanded | mass_matrix: which torque the data held
  IdentifiedFit fit;
  std::vector<IdentifiedParameter> base;
  std::vector<IdentifiedFriction> friction;  // per joint, 0-based; empty: no friction columns
  // Eq. 2.12's D_j / K_j in s per joint (a property of the drive, not of the rigid-body model
  // the generator emits, which ignores it); empty: the fit had no elasticity columns.
  std::vector<IdentifiedParameter> elasticity;
};

// Reads and checks a parameter file: format, robot, a finite value and a bound >= 0 for
// every base parameter and friction term, friction entries with joint numbers >= 1. Throws
// DescriptionError naming the file, the line, the field and the value (for a document that
// is not a mapping at all: "not a tauguard-identification-1 file"). The one reader of the
// format: the generator, tauguard-band and tauguard-identify-validate use it.
IdentifiedParameters load_identified_parameters(const std::string& path);
IdentifiedParameters load_identified_parameters_string(const std::string& text, const std::string& file);

// The file's text (17 significant digits, so that it reads back to the same values), and
// the file written; std::runtime_error naming the path when it cannot be written.
std::string identified_parameters_yaml(const IdentifiedParameters& p);
void save_identified_parameters(const std::string& path, const IdentifiedParameters& p);

}  // namespace tauguard::robot
