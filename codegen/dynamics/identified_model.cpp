#include "tauguard/codegen/dynamics/identified_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace tauguard::dynamics {
namespace {

using robot::DescriptionError;
using robot::kParamsPerLink;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// Why the classical parameters th (about the link origin) are no physically consistent
// body, if they are not: for a link the description declares lumped, a mass >= 0 and a
// positive semi-definite inertia (as robot::validate asks); otherwise a rigid body.
std::optional<std::string> body_problem(const double* th, bool lumped) {
  const double m = th[robot::M];
  if (lumped ? !(m >= 0) : !(m > 0)) return "mass " + number(m) + " kg";
  Eigen::Matrix3d I;
  I << th[robot::XX], th[robot::XY], th[robot::XZ], th[robot::XY], th[robot::YY], th[robot::YZ], th[robot::XZ],
      th[robot::YZ], th[robot::ZZ];
  const Eigen::Vector3d c =
      m > 0 ? Eigen::Vector3d(Eigen::Vector3d(th[robot::MX], th[robot::MY], th[robot::MZ]) / m) : Eigen::Vector3d::Zero();
  const Eigen::Matrix3d Ic = I - m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  if (lumped) {
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Ic).eigenvalues();
    if (ev(0) < -1e-12 * std::max(1.0, ev.cwiseAbs().maxCoeff())) {
      return "inertia not positive semi-definite (principal moments " + number(ev(0)) + ", " + number(ev(1)) + ", " +
             number(ev(2)) + ")";
    }
    return std::nullopt;
  }
  if (const auto p = robot::rigid_body_problem({m, c, Ic})) return p->field + ": " + p->what;
  return std::nullopt;
}

}  // namespace

IdentifiedModel with_identified_parameters(const robot::RobotDescription& nominal, const BaseParameterSet& base,
                                           const robot::IdentifiedParameters& id, const std::string& name) {
  const std::string& file = id.file;
  if (id.robot != nominal.name) {
    throw DescriptionError(file + ": robot: '" + id.robot + "', but the description " + nominal.file + " is '" +
                           nominal.name + "'");
  }
  const std::size_t nb = base.independent.size();
  if (id.base.size() != nb) {
    throw DescriptionError(file + ": base_parameters: " + std::to_string(id.base.size()) + " entries, " + nominal.name +
                           " has " + std::to_string(nb) + " base parameters");
  }
  for (std::size_t k = 0; k < nb; ++k) {
    if (id.base[k].name != base.names[k]) {
      throw DescriptionError(file + ": base_parameters[" + std::to_string(k) + "].name: '" + id.base[k].name +
                             "', expected '" + base.names[k] + "' (the generator's order)");
    }
  }
  const int n = nominal.dof();
  if (static_cast<int>(id.friction.size()) > n) {
    throw DescriptionError(file + ": friction: joint " + std::to_string(id.friction.size()) + ", " + nominal.name +
                           " has " + std::to_string(n) + " joints");
  }

  // The model's classical parameters: theta_b on the kept columns, zero on all others, so
  // that the generated expressions hold the identified numbers themselves (a nonzero
  // regrouped parameter would cancel against its kept one and leave 1e-18 constants).
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(nominal.classical_parameters().size());
  for (std::size_t k = 0; k < nb; ++k) theta(base.independent[k]) = id.base[k].value;
  // A physical reading, for the user only: the description's values on the regrouped
  // columns and the kept ones solved from theta_b[k] = theta[k] + sum_j beta[k][j] theta[j].
  Eigen::VectorXd physical = nominal.classical_parameters();
  for (std::size_t k = 0; k < nb; ++k) {
    double regrouped = 0;
    for (std::size_t j = 0; j < base.dropped.size(); ++j) {
      regrouped += base.beta(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) * physical(base.dropped[j]);
    }
    physical(base.independent[k]) = id.base[k].value - regrouped;
  }

  IdentifiedModel out;
  out.robot = nominal;
  out.robot.name = name;
  for (int i = 0; i < n; ++i) {
    robot::Link& l = out.robot.links[static_cast<std::size_t>(i)];
    std::array<double, kParamsPerLink> exact{};
    for (int p = 0; p < kParamsPerLink; ++p) exact[static_cast<std::size_t>(p)] = theta(kParamsPerLink * i + p);
    l.identified_classical = exact;
    if (const auto problem = body_problem(physical.data() + kParamsPerLink * i, l.lumped_reason.has_value())) {
      out.warnings.push_back("with the description's values for its regrouped parameters, link " + std::to_string(i + 1) +
                             " (" + l.name + ") would be no consistent rigid body (" + *problem +
                             "); the model's base parameters are the identified ones either way");
    }
  }

  bool any_friction = false;
  for (const auto& f : id.friction) any_friction = any_friction || f.any();
  if (any_friction && id.torque == "commanded") {
    for (int j = 0; j < static_cast<int>(id.friction.size()); ++j) {
      const auto& f = id.friction[static_cast<std::size_t>(j)];
      if (!f.any()) continue;
      robot::Friction& d = out.robot.joints[static_cast<std::size_t>(j)].friction;
      d.coulomb_pos = f.coulomb_positive ? f.coulomb_positive->value : 0.0;
      d.coulomb_neg = f.coulomb_negative ? f.coulomb_negative->value : 0.0;
      d.viscous = f.viscous ? f.viscous->value : 0.0;
      d.lugre.reset();
    }
    out.friction_replaced = true;
  } else if (any_friction) {
    out.warnings.push_back("the friction of a '" + id.torque +
                           "' fit is not the motor-side friction the generated constants hold; the description's is "
                           "kept (the detector's link friction is one of its parameters: docs/identification.md)");
  }
  return out;
}

}  // namespace tauguard::dynamics
