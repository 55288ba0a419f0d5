// The bounds a robot's model-based collision threshold (thesis eq. 3.36) is built from,
// read from a tauguard-model-band-1 YAML file (docs/robot-description.md, "Model band"):
// B_Q, the bound on the estimation error of every component of
//   Q = [qdd; qd_i qd_j (i < j); qd_i^2; 1]       (eq. 3.11, 3.26)
// and B_theta, the bound on the error of every base parameter (eq. 3.27, 3.40); and how
// the cross term and the velocity terms of eq. 3.36 are evaluated (exact or bound).
#pragma once

#include <Eigen/Dense>
#include <ostream>
#include <string>
#include <vector>

#include "tauguard/formats/robot/description.hpp"

namespace tauguard::robot {

struct ModelBand {
  std::string file;    // as given to the loader, for messages
  std::string robot;   // the robot's name; equal to the description's
  std::string source;  // where the numbers come from
  std::vector<double> qdd;          // per joint, rad/s^2
  std::vector<double> qd_products;  // per pair i < j in Q's order (i major), rad^2/s^2
  std::vector<double> qd_squares;   // per joint, rad^2/s^2
  // B_theta: relative * |theta_hat[p]| (eq. 3.40), or one absolute value per base parameter.
  bool theta_is_relative = true;
  double theta_relative = 0;
  std::vector<double> theta_absolute;
  // The cross term sum_p sum_k |Y_kjp(q)| B_Q[k] B_theta[p] of eq. 3.36: evaluated at the
  // state (exact), or replaced per joint by a constant proven to bound it over the robot's
  // declared ranges (bound: the default, far fewer operations, B_c a little looser).
  enum class CrossTerm { exact, bound };
  CrossTerm cross_term = CrossTerm::bound;
  // The velocity terms of eq. 3.36's first sum, sum over the k of qd_i qd_j and qd_i^2 of
  // |Y_kj(q) theta_hat| B_Q[k] (Coriolis and centrifugal coefficients times bounds of
  // ~5e-5 rad^2/s^2): evaluated at the state (exact), or replaced per joint by a constant
  // proven to bound them over the declared ranges (bound: the default, as for cross_term).
  enum class VelocityTerms { exact, bound };
  VelocityTerms velocity_terms = VelocityTerms::bound;

  // B_Q over the l = (n^2 + 3n + 2) / 2 components of Q; the constant 1 is exact (0).
  std::vector<double> b_q() const;
  // B_theta in the units of each base parameter, for the base parameter values theta_hat.
  std::vector<double> b_theta(const Eigen::VectorXd& theta_hat) const;
};

// Reads and validates a band file for `robot`, whose model has `base_parameters` base
// parameters. Throws DescriptionError naming the file, the line, the field and the value.
ModelBand load_model_band(const std::string& path, const RobotDescription& robot, std::size_t base_parameters);
ModelBand load_model_band_string(const std::string& text, const std::string& file, const RobotDescription& robot,
                                 std::size_t base_parameters);

// The writer (tauguard-band writes band files through it): every bound rounded UP to 6
// significant digits, so that a file never states less than was measured; the comment
// lines first, each behind "# ". Writes `cross_term` and `velocity_terms` as the band has
// them and the relative B_theta with 17 digits.
void write_model_band(std::ostream& out, const ModelBand& band, const std::vector<std::string>& comment_lines);
// "%.6g" of v rounded up (v >= 0), as the writer prints every bound.
std::string bound_text(double v);

// The band file that belongs to a YAML robot description by name: robots/X.yaml ->
// robots/X_model_band.yaml; "" for other files (a URDF's robot has its own name).
std::string default_model_band_path(const std::string& robot_path);

}  // namespace tauguard::robot
