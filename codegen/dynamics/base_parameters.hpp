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
  // Columns that do not affect the torques: zero to rounding, or too weak to matter at the
  // description's resolution (see BaseParameterOptions::tolerance).
  std::vector<int> unidentifiable;
  std::vector<int> known_zero;   // columns removed by the description's zero pattern
  std::vector<int> known_zero_effective;  // those of them that would affect the torques
  Eigen::MatrixXd beta;          // independent x dropped
  Eigen::VectorXd values;        // theta_b for the description's parameters
  std::vector<std::string> names;  // e.g. ZZ1R (R: the parameter absorbs others)
  int numeric_rank = 0;          // SVD rank of the stacked regressor, a cross-check
  double smallest_kept_residual = 0;   // relative residual of the least independent kept column
  double largest_dropped_residual = 0; // relative residual of the most nearly independent dropped one
  // Of the columns found too weak to matter, the largest norm relative to the strongest
  // column of its link and kind (0 when there is none; for exact geometry there is none).
  double largest_weak_ratio = 0;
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
  // The description's resolution, used twice. (1) A column is too weak to matter when its
  // norm is at most this times that of the strongest column of its link and kind (inertia
  // XX..ZZ, first moments MX..MZ): a right angle rounded in a link's own frame (a standard-DH
  // twist written 1.5708, pi/2 + 3.7e-6 rad, past the importers' snapping) gives the inertia
  // entries that are exactly without effect for the exact geometry an effect of that order
  // (7.3e-6 for the PUMA 560 with its twists so rounded); kept, such a column would stand
  // for its link's strong ones with coefficients near 1e5. (2) A column is dependent when the
  // part of it (scaled to unit norm) outside the span of the columns kept before it is at
  // most this: not the machine's precision (exact dependences leave 1e-16) but the
  // description's, since the same rounding tilts a dependent column out of the span by
  // about the angle (5.2e-6 for Universal Robots' UR5e description with its right angles
  // written 1.5708). At 1e-7 both made a parameter without effect look identifiable: one
  // base parameter more than the exact geometry has. 1e-4 lies far from both and from what
  // the shipped robots, the UR5e and the tests' random arms have (their weakest column is
  // 3e-3 of its kind, their weakest independent residual 0.27); a parameter that moves the
  // torques by less than 1e-4 of its kind's share is not identifiable from data either.
  // The price: Y_b theta_b may differ from the full model by up to that share of the
  // dropped and weak parameters' torque (1.8e-12 relative measured on the UR5e written with
  // 1.5708), while M, C, g and tau are derived from the classical parameters and are not
  // affected (docs/model-derivation.md, "Base parameters").
  double tolerance = 1e-4;
  bool closed_form = true;
};

BaseParameterSet find_base_parameters(const robot::RobotDescription& robot, const BaseParameterOptions& opt = {});

// Stacked full regressor (rows: samples x joints, columns: 11 n classical parameters) at
// random states inside the joint limits; exposed for tests.
Eigen::MatrixXd stacked_regressor(const robot::RobotDescription& robot, int samples, unsigned long long seed);

}  // namespace tauguard::dynamics
