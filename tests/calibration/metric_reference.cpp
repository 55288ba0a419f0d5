#include "metric_reference.hpp"

#include <stdexcept>

#include "support/kdl_reference.hpp"

namespace tauguard::test {
namespace {

// The link with classical parameter `p` (about the link frame origin) raised by `delta`,
// the others unchanged: through (I_origin, m c, m, Ia) and back to the description's
// (m, c, I_com) by the parallel-axis theorem.
robot::Link raised(const robot::Link& l, int p, double delta) {
  const double m = l.mass;
  const Eigen::Vector3d c = l.com;
  const auto shift = [](double mass, const Eigen::Vector3d& com) {
    return Eigen::Matrix3d(mass * (com.squaredNorm() * Eigen::Matrix3d::Identity() - com * com.transpose()));
  };
  Eigen::Matrix3d I = l.inertia_com + shift(m, c);
  Eigen::Vector3d h = m * c;
  double mass = m, ia = l.rotor_inertia;
  switch (p) {
    case robot::XX: I(0, 0) += delta; break;
    case robot::YY: I(1, 1) += delta; break;
    case robot::ZZ: I(2, 2) += delta; break;
    case robot::XY: I(0, 1) += delta; I(1, 0) += delta; break;
    case robot::XZ: I(0, 2) += delta; I(2, 0) += delta; break;
    case robot::YZ: I(1, 2) += delta; I(2, 1) += delta; break;
    case robot::MX: h(0) += delta; break;
    case robot::MY: h(1) += delta; break;
    case robot::MZ: h(2) += delta; break;
    case robot::M: mass += delta; break;
    case robot::IA: ia += delta; break;
    default: throw std::logic_error("no classical parameter " + std::to_string(p));
  }
  if (!(mass > 0)) throw std::logic_error("reference_base_regressor needs positive link masses");
  robot::Link out = l;
  out.mass = mass;
  out.com = h / mass;
  out.inertia_com = I - shift(mass, out.com);
  out.rotor_inertia = ia;
  return out;
}

}  // namespace

Eigen::VectorXd reference_q_term(const robot::RobotDescription& robot, const Eigen::VectorXd& q,
                                 const std::vector<double>& b_q) {
  const int n = robot.dof();
  const KdlReference kdl(robot);
  const Eigen::MatrixXd M = kdl.mass_matrix(q);
  auto c = [&](const Eigen::VectorXd& v) { return kdl.coriolis(q, v); };
  auto e = [n](int i) { return Eigen::VectorXd(Eigen::VectorXd::Unit(n, i)); };
  Eigen::VectorXd a = Eigen::VectorXd::Zero(n);
  std::size_t k = 0;
  for (int i = 0; i < n; ++i, ++k) a += M.col(i).cwiseAbs() * b_q.at(k);
  for (int i = 0; i < n; ++i) {
    for (int m = i + 1; m < n; ++m, ++k) {
      a += (c(e(i) + e(m)) - c(e(i)) - c(e(m))).cwiseAbs() * b_q.at(k);
    }
  }
  for (int i = 0; i < n; ++i, ++k) a += c(e(i)).cwiseAbs() * b_q.at(k);
  a += kdl.gravity(q).cwiseAbs() * b_q.at(k++);
  if (k != b_q.size()) throw std::logic_error("reference_q_term: B_Q has the wrong size");
  return a;
}

Eigen::MatrixXd reference_base_regressor(const robot::RobotDescription& robot, const std::vector<int>& independent,
                                         const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                         const Eigen::VectorXd& qdd) {
  const Eigen::VectorXd tau = KdlReference(robot).inverse_dynamics(q, qd, qdd);
  Eigen::MatrixXd Y(robot.dof(), static_cast<Eigen::Index>(independent.size()));
  for (std::size_t p = 0; p < independent.size(); ++p) {
    const int link = independent[p] / robot::kParamsPerLink, param = independent[p] % robot::kParamsPerLink;
    robot::RobotDescription r = robot;
    r.links[static_cast<std::size_t>(link)] = raised(robot.links[static_cast<std::size_t>(link)], param, 1.0);
    Y.col(static_cast<Eigen::Index>(p)) = KdlReference(r).inverse_dynamics(q, qd, qdd) - tau;
  }
  return Y;
}

Eigen::VectorXd reference_theta_term(const Eigen::MatrixXd& Y, const std::vector<double>& b_theta) {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(Y.rows());
  for (Eigen::Index p = 0; p < Y.cols(); ++p) b += Y.col(p).cwiseAbs() * b_theta.at(static_cast<std::size_t>(p));
  return b;
}

}  // namespace tauguard::test
