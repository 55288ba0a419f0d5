// The identification's result (tauguard-identification-1, written by tauguard-identify;
// docs/identification.md describes every field) as the generator reads it: the estimated
// base parameters with their bounds, and the friction per joint when the fit had friction
// columns. The generator turns it into the detector's model (dynamics/identified_model.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace tauguard::robot {

struct IdentifiedParameter {
  std::string name;  // as in the model's base parameter list, e.g. "ZZ1R"
  double value = 0;
  double bound = 0;  // the file's bound on the error (k standard errors, see the format)
  bool significant = true;
};

struct IdentifiedFriction {
  // N m, N m s/rad; each with its bound, like a base parameter (name empty).
  std::optional<IdentifiedParameter> coulomb_positive, coulomb_negative, viscous;
  bool any() const { return coulomb_positive || coulomb_negative || viscous; }
};

struct IdentifiedParameters {
  std::string file;    // as given to the loader, for messages
  std::string robot;   // the model the fit was made for
  std::string torque;  // sensor | commanded | mass_matrix: which torque the data held
  std::string method;  // relative_weight_elimination | least_squares
  std::vector<IdentifiedParameter> base;
  std::vector<IdentifiedFriction> friction;  // per joint, 0-based; empty: no friction columns
};

// Reads and checks a parameter file: format, robot, a finite value and a bound >= 0 for
// every base parameter and friction term, friction entries with joint numbers >= 1. Throws
// DescriptionError naming the file, the line, the field and the value (for a document that
// is not a mapping at all: "not a tauguard-identification-1 file"). The one reader of the
// format: the generator, tauguard-band and tauguard-identify-validate use it.
IdentifiedParameters load_identified_parameters(const std::string& path);
IdentifiedParameters load_identified_parameters_string(const std::string& text, const std::string& file);

}  // namespace tauguard::robot
