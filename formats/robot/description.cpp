#include "tauguard/formats/robot/description.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace tauguard::robot {
namespace {

// Index of the multiple of 90 degrees the angle is within 1e-9 rad of, or nullopt.
std::optional<long> quarter_turns(double angle) {
  const double k = std::round(angle / (std::numbers::pi / 2));
  if (std::abs(angle - k * (std::numbers::pi / 2)) < 1e-9) return static_cast<long>(k);
  return std::nullopt;
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(9);
  os << v;
  return os.str();
}

}  // namespace

double snapped_sin(double angle) {
  if (auto k = quarter_turns(angle)) {
    static constexpr double table[4] = {0, 1, 0, -1};
    return table[((*k % 4) + 4) % 4];
  }
  return std::sin(angle);
}

double snapped_cos(double angle) {
  if (auto k = quarter_turns(angle)) {
    static constexpr double table[4] = {1, 0, -1, 0};
    return table[((*k % 4) + 4) % 4];
  }
  return std::cos(angle);
}

Transform rot_x(double a) {
  Transform t;
  const double c = snapped_cos(a), s = snapped_sin(a);
  t.R << 1, 0, 0, 0, c, -s, 0, s, c;
  return t;
}

Transform rot_z(double a) {
  Transform t;
  const double c = snapped_cos(a), s = snapped_sin(a);
  t.R << c, -s, 0, s, c, 0, 0, 0, 1;
  return t;
}

Transform trans(double x, double y, double z) {
  Transform t;
  t.p = {x, y, z};
  return t;
}

void snap_rotation(Eigen::Matrix3d& R) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double& v = R(i, j);
      for (double exact : {-1.0, 0.0, 1.0}) {
        if (std::abs(v - exact) < 1e-12) v = exact;
      }
    }
  }
}

const char* param_name(int p) {
  static constexpr const char* names[kParamsPerLink] = {"XX", "XY", "XZ", "YY", "YZ", "ZZ",
                                                        "MX", "MY", "MZ", "M",  "IA"};
  return names[p];
}

std::optional<int> param_from_name(const std::string& s) {
  for (int p = 0; p < kParamsPerLink; ++p) {
    if (s == param_name(p)) return p;
  }
  return std::nullopt;
}

std::array<double, kParamsPerLink> Link::classical() const {
  if (identified_classical) return *identified_classical;
  // Inertia about the link origin by the parallel-axis theorem: I_O = I_c + m (c'c 1 - c c').
  const Eigen::Matrix3d I =
      inertia_com + mass * (com.squaredNorm() * Eigen::Matrix3d::Identity() - com * com.transpose());
  const Eigen::Vector3d h = mass * com;
  return {I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2), h.x(), h.y(), h.z(), mass, rotor_inertia};
}

RigidBodyInertia moved(const RigidBodyInertia& b, const Transform& b_to_a) {
  return {b.mass, b_to_a.R * b.com + b_to_a.p, b_to_a.R * b.inertia_com * b_to_a.R.transpose()};
}

RigidBodyInertia combined(const RigidBodyInertia& a, const RigidBodyInertia& b) {
  const double m = a.mass + b.mass;
  if (m == 0) {
    // Massless bodies (a lumped link with inertia only) have no COM to weigh; their inertia
    // is about a point that does not matter for a zero mass, so it adds as it is.
    return {0, Eigen::Vector3d::Zero(), a.inertia_com + b.inertia_com};
  }
  const Eigen::Vector3d c = (a.mass * a.com + b.mass * b.com) / m;
  auto about_c = [&c](const RigidBodyInertia& x) -> Eigen::Matrix3d {
    const Eigen::Vector3d d = x.com - c;
    return x.inertia_com + x.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  };
  return {m, c, about_c(a) + about_c(b)};
}

void attach(Link& link, const RigidBodyInertia& body) {
  const RigidBodyInertia merged = combined({link.mass, link.com, link.inertia_com}, body);
  link.mass = merged.mass;
  link.com = merged.com;
  link.inertia_com = merged.inertia_com;
}

Eigen::VectorXd RobotDescription::classical_parameters() const {
  Eigen::VectorXd theta(kParamsPerLink * dof());
  for (int i = 0; i < dof(); ++i) {
    const auto c = links[static_cast<std::size_t>(i)].classical();
    for (int p = 0; p < kParamsPerLink; ++p) {
      const bool zero = !known_zero.empty() && known_zero[static_cast<std::size_t>(i)][static_cast<std::size_t>(p)];
      theta(kParamsPerLink * i + p) = zero ? 0.0 : c[static_cast<std::size_t>(p)];
    }
  }
  return theta;
}

std::string RobotDescription::parameter_label(int index) const {
  return std::string(param_name(index % kParamsPerLink)) + std::to_string(index / kParamsPerLink + 1);
}

double RobotDescription::length(const LengthRef& l) const {
  const Joint& j = joints[static_cast<std::size_t>(l.joint)];
  return (l.in_post ? j.post.p : j.pre.p)(l.component);
}

void RobotDescription::set_length(const LengthRef& l, double v) {
  Joint& j = joints[static_cast<std::size_t>(l.joint)];
  (l.in_post ? j.post.p : j.pre.p)(l.component) = v;
}

void validate(const RobotDescription& r) {
  auto fail = [&r](const std::string& where, const std::string& what) {
    throw DescriptionError(r.file + ": " + where + ": " + what);
  };
  if (r.joints.empty()) fail("joints", "the chain has no revolute joint");
  if (r.links.size() != r.joints.size()) fail("links", "one link per joint is required");
  if (!r.gravity.allFinite()) fail("gravity", "not finite");
  for (std::size_t i = 0; i < r.joints.size(); ++i) {
    const Joint& j = r.joints[i];
    const Link& l = r.links[i];
    const std::string jw = "joints[" + std::to_string(i) + "] (joint '" + j.name + "', link '" + l.name + "')";
    if (std::abs(j.axis.norm() - 1.0) > 1e-9) fail(jw + ".axis", "not a unit vector");
    const JointLimits& lim = j.limits;
    if (!(lim.position_min < lim.position_max)) {
      fail(jw + ".limits.position", "lower limit " + fmt(lim.position_min) + " rad is not below upper limit " +
                                        fmt(lim.position_max) + " rad");
    }
    if (!(lim.velocity > 0)) fail(jw + ".limits.velocity", "must be positive, got " + fmt(lim.velocity));
    if (!(lim.acceleration > 0)) fail(jw + ".limits.acceleration", "must be positive, got " + fmt(lim.acceleration));
    if (!(lim.torque > 0)) fail(jw + ".limits.torque", "must be positive, got " + fmt(lim.torque));
    const Friction& f = j.friction;
    if (!(f.coulomb_pos >= 0)) fail(jw + ".friction.coulomb_pos", "must be >= 0, got " + fmt(f.coulomb_pos));
    if (!(f.coulomb_neg <= 0)) {
      fail(jw + ".friction.coulomb_neg", "must be <= 0 (the friction torque for negative velocity), got " +
                                             fmt(f.coulomb_neg));
    }
    if (!(f.viscous >= 0)) fail(jw + ".friction.viscous", "must be >= 0, got " + fmt(f.viscous));
    if (f.lugre) {
      const LuGre& g = *f.lugre;
      if (!(g.sigma0 > 0)) fail(jw + ".friction.lugre.sigma0", "must be positive, got " + fmt(g.sigma0));
      if (!(g.sigma1 >= 0)) fail(jw + ".friction.lugre.sigma1", "must be >= 0, got " + fmt(g.sigma1));
      if (!(g.sigma2 >= 0)) fail(jw + ".friction.lugre.sigma2", "must be >= 0, got " + fmt(g.sigma2));
      if (!(g.coulomb > 0)) fail(jw + ".friction.lugre.coulomb", "must be positive, got " + fmt(g.coulomb));
      if (!(g.stiction >= g.coulomb)) {
        fail(jw + ".friction.lugre.stiction", "must be >= coulomb " + fmt(g.coulomb) + ", got " + fmt(g.stiction));
      }
      if (!(g.stribeck_velocity > 0)) {
        fail(jw + ".friction.lugre.stribeck_velocity", "must be positive, got " + fmt(g.stribeck_velocity));
      }
    }
    if (f.sigmoid) {
      if (f.lugre) fail(jw + ".friction.sigmoid", "a joint has one friction law: 'lugre' or 'sigmoid', not both");
      if (const auto problem = sigmoid_problem(*f.sigmoid)) fail(jw + ".friction.sigmoid." + problem->field, problem->what);
    }

    const std::string lw = jw + ".link";
    if (!(l.rotor_inertia >= 0)) fail(lw + ".rotor_inertia", "must be >= 0, got " + fmt(l.rotor_inertia));
    if (l.lumped_reason) {
      if (!std::isfinite(l.mass) || l.mass < 0) fail(lw + ".mass", "negative or not finite: " + fmt(l.mass));
      if (!l.com.allFinite()) fail(lw + ".com", "not finite");
      if (!l.inertia_com.allFinite()) fail(lw + ".inertia_com", "not finite");
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(l.inertia_com);
      const Eigen::Vector3d ev = eig.eigenvalues();  // ascending
      if (ev(0) < -1e-12 * std::max(1.0, ev.cwiseAbs().maxCoeff())) {
        fail(lw + ".inertia_com", "not positive semi-definite (principal moments " + fmt(ev(0)) + ", " + fmt(ev(1)) +
                                      ", " + fmt(ev(2)) + ")");
      }
      continue;
    }
    if (const auto problem = rigid_body_problem({l.mass, l.com, l.inertia_com})) {
      const bool can_lump = problem->field != "com" && problem->what.find("not finite") == std::string::npos;
      fail(lw + "." + problem->field,
           problem->what + (can_lump ? "; declare 'lumped: <reason>' if this is intended" : ""));
    }
  }
}

std::optional<BodyProblem> sigmoid_problem(const Sigmoid& s) {
  // phi1 < 0 would make the friction push the joint along (it would feed energy in);
  // phi2 <= 0 flips the law or flattens it to zero.
  if (!(std::isfinite(s.phi1) && s.phi1 >= 0)) return BodyProblem{"phi1", "must be finite and >= 0, got " + fmt(s.phi1)};
  if (!(std::isfinite(s.phi2) && s.phi2 > 0)) return BodyProblem{"phi2", "must be finite and positive, got " + fmt(s.phi2)};
  if (!std::isfinite(s.phi3)) return BodyProblem{"phi3", "must be finite, got " + fmt(s.phi3)};
  return std::nullopt;
}

std::optional<BodyProblem> rigid_body_problem(const RigidBodyInertia& b) {
  if (!std::isfinite(b.mass) || b.mass < 0) return BodyProblem{"mass", "negative or not finite: " + fmt(b.mass)};
  if (b.mass == 0) return BodyProblem{"mass", "zero mass is not a rigid body"};
  if (!b.com.allFinite()) return BodyProblem{"com", "not finite"};
  const Eigen::Matrix3d& I = b.inertia_com;
  if (!I.allFinite()) return BodyProblem{"inertia_com", "not finite"};
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  const Eigen::Vector3d ev = eig.eigenvalues();  // ascending
  const std::string evs = "principal moments " + fmt(ev(0)) + ", " + fmt(ev(1)) + ", " + fmt(ev(2));
  const double tol = 1e-12 * std::max(1.0, ev.cwiseAbs().maxCoeff());
  if (ev(0) <= tol) return BodyProblem{"inertia_com", "not positive-definite (" + evs + ")"};
  if (ev(0) + ev(1) < ev(2) - tol) {
    return BodyProblem{"inertia_com", "violates the triangle inequality (" + evs + ": " + fmt(ev(0)) + " + " +
                                          fmt(ev(1)) + " < " + fmt(ev(2)) + ")"};
  }
  return std::nullopt;
}

}  // namespace tauguard::robot
