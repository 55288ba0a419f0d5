// The detector's model from an identification (thesis Chapter 2) instead of the published
// parameters: a robot description whose classical parameters regroup to exactly the
// identified base parameters, so that everything the generator derives from it (M, C'qd, g,
// the regressor pieces, the model band) is the identified model.
//
// Only base parameters are identifiable; a description needs all classical ones. The
// model's classical parameters (Link::identified_classical, which is all the generator
// reads) are theta_b on the kept columns (BaseParameterSet::independent) and zero on the
// regrouped, unidentifiable and known-zero ones: then regroup(theta) = theta_b, and every
// torque the model computes is Y_b(q, qd, qdd) theta_b_identified. The links' mass, com and
// inertia_com keep the description's values and are not used. As a diagnosis, the
// parameters are also completed physically (the description's values on the regrouped
// columns, the kept ones solved from theta_b[k] = theta[k] + sum_j beta[k][j] theta[j]);
// a link that is then no consistent rigid body (identified inertias may be slightly
// indefinite, eliminated ones zero) is reported, not refused.
#pragma once

#include <string>
#include <vector>

#include "tauguard/codegen/dynamics/base_parameters.hpp"
#include "tauguard/formats/robot/description.hpp"
#include "tauguard/formats/robot/identified_parameters.hpp"

namespace tauguard::dynamics {

struct IdentifiedModel {
  robot::RobotDescription robot;      // renamed, with the identified parameters
  std::vector<std::string> warnings;  // links with no consistent physical reading, friction left as it was
  bool friction_replaced = false;
};

// `base` is find_base_parameters(nominal). The file must be for nominal's robot and list
// its base parameters by name, in order. The friction of a `commanded` fit (the motor-side
// friction the detector's motor-torque observer compensates) replaces the description's
// Coulomb and viscous friction (and a LuGre model) on every joint the fit has friction
// columns for; a `sensor` fit's friction is link-side and is left to the detector's
// parameters (a warning says so). Throws DescriptionError, naming the file and field, for
// a file that is not for this robot's model.
IdentifiedModel with_identified_parameters(const robot::RobotDescription& nominal, const BaseParameterSet& base,
                                           const robot::IdentifiedParameters& identified, const std::string& name);

}  // namespace tauguard::dynamics
