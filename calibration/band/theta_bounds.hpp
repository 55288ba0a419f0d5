// B_Theta (eq. 3.27) for the band file: relative (eq. 3.40, B_theta[p] = r |theta_hat[p]|)
// or absolute per base parameter from identification confidence intervals, read from a
// small YAML file (docs/calibration-band.md):
//
//   format: tauguard-theta-bounds-1
//   robot: lwr4                  # must equal the robot description's name
//   confidence: 0.95             # optional, the intervals' level (reported, not used)
//   half_width: [ ... ]          # one per base parameter, in the order of kBaseParameters
//   source: "identification run of 2026-11-02, t-statistics of Table 2.6"
//
// half_width[p] is the half-width of parameter p's confidence interval, in its own unit; it
// becomes B_Theta.absolute[p]. Unknown fields are errors.
//
// The file may also be tauguard-identify's parameter file (tauguard-identification-1,
// docs/identification.md): then half_width[p] is base parameter p's `bound` (k standard
// errors of the fit, or for an eliminated parameter its first |estimate| plus that), its
// names checked against the model's. Those bounds are statistical: the validation on
// simulated robots found systematic errors they do not cover.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace tauguard::calibration::band {

class ThetaBoundsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ThetaBounds {
  std::string file;
  std::string robot;
  double confidence = 0;  // 0: not given
  std::vector<double> half_width;
  std::string source;
};

// Checks the count (and, for a parameter file, the names) against the model's base
// parameters; every value finite and >= 0. Errors name the file, the line, the field and
// the value.
ThetaBounds load_theta_bounds(const std::string& path, const std::string& robot_name,
                              const std::vector<std::string>& base_names);

}  // namespace tauguard::calibration::band
