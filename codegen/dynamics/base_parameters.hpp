// Base (minimal) inertial parameters of a robot, found numerically from the rank of the
// full regressor over random states, then written in closed form in the DH lengths.
//
// The regressor's columns are taken in a fixed order of preference and a column is kept
// when it is independent of those kept before it (Gram-Schmidt on columns stacked over
// random samples). The order keeps XX, XY, XZ, YZ, ZZ, MX, MY, Ia of every link first and
// then MZ, M, YY from the base outwards, so that, as in Khalil and Dombre's regrouping
// rules (and the thesis's Table 2.6), YY_j, MZ_j and M_j are the parameters that are
// regrouped into others. Each kept parameter k then stands for
//   theta_b[k] = theta[k] + sum_j beta[k][j] theta[j]   (j over the dropped parameters).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "tauguard/formats/robot/description.hpp"

namespace tauguard::dynamics {

struct ClosedFormTerm {
  int classical = 0;                 // index into the classical parameter vector
  double coefficient = 0;            // numeric value for the description's lengths
  // Polynomial in the lengths: (integer-rounded coefficient, exponent per length).
  std::vector<std::pair<double, std::vector<int>>> monomials;
};

struct BaseParameterSet {
  int dof = 0;
  std::vector<int> independent;  // classical column kept for each base parameter
  std::vector<int> dropped;      // identifiable classical columns regrouped into others
  std::vector<int> unidentifiable;  // columns that never affect the torques
  std::vector<int> known_zero;   // columns removed by the description's zero pattern
  std::vector<int> known_zero_effective;  // those of them that would affect the torques
  Eigen::MatrixXd beta;          // independent x dropped
  Eigen::VectorXd values;        // theta_b for the description's parameters
  std::vector<std::string> names;  // e.g. ZZ1R (R: the parameter absorbs others)
  int numeric_rank = 0;          // SVD rank of the stacked regressor, a cross-check
  double smallest_kept_residual = 0;   // relative residual of the least independent kept column
  double largest_dropped_residual = 0; // relative residual of the most nearly independent dropped one
  // Closed form: terms per base parameter; closed_form_exact is false when the lengths
  // polynomial fit did not reproduce beta (then only numeric coefficients are given).
  std::vector<std::vector<ClosedFormTerm>> terms;
  bool closed_form_exact = false;
  std::vector<std::string> length_names;
  int samples = 0;

  // theta_b for a classical parameter vector (the regrouping is linear).
  Eigen::VectorXd regroup(const Eigen::VectorXd& classical) const;
};

struct BaseParameterOptions {
  int samples = 40;             // random states stacked for the rank analysis
  unsigned long long seed = 20130901;
  double tolerance = 1e-7;      // relative residual below which a column is dependent
  bool closed_form = true;
};

BaseParameterSet find_base_parameters(const robot::RobotDescription& robot, const BaseParameterOptions& opt = {});

// Stacked full regressor (rows: samples x joints, columns: 11 n classical parameters) at
// random states inside the joint limits; exposed for tests.
Eigen::MatrixXd stacked_regressor(const robot::RobotDescription& robot, int samples, unsigned long long seed);

}  // namespace tauguard::dynamics
