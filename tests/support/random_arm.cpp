#include "support/random_arm.hpp"

#include <numbers>

namespace tauguard::test {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

robot::Link random_link(int i, std::mt19937_64& rng) {
  robot::Link l;
  l.name = "link" + std::to_string(i + 1);
  l.mass = uniform(rng, 0.2, 8.0);
  l.com = {uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2)};
  // Principal moments from a random mass distribution: I = diag(b+c, a+c, a+b) with
  // a, b, c >= 0 the second moments along the axes, which satisfies the triangle inequality.
  const double a = uniform(rng, 0.001, 0.05), b = uniform(rng, 0.001, 0.05), c = uniform(rng, 0.001, 0.05);
  const Eigen::Vector3d principal(b + c, a + c, a + b);
  const Eigen::Matrix3d R = Eigen::Quaterniond(Eigen::Vector4d::NullaryExpr([&](Eigen::Index) {
                                                 return std::normal_distribution<double>()(rng);
                                               }).normalized())
                                .toRotationMatrix();
  l.inertia_com = R * principal.asDiagonal() * R.transpose();
  l.rotor_inertia = uniform(rng, 0.0, 1.0) < 0.5 ? 0.0 : uniform(rng, 0.01, 0.5);
  return l;
}

}  // namespace

robot::RobotDescription random_arm(int dof, std::mt19937_64& rng) {
  robot::RobotDescription r;
  r.name = "random" + std::to_string(dof);
  r.file = "<random arm>";
  const bool mdh = uniform(rng, 0, 1) < 0.5;
  r.convention = mdh ? "modified_dh" : "standard_dh";
  r.gravity = {uniform(rng, -1, 1), uniform(rng, -1, 1), -9.81};
  for (int i = 0; i < dof; ++i) {
    const double pick = uniform(rng, 0, 1);
    const double alpha = pick < 0.3 ? std::numbers::pi / 2 : pick < 0.5 ? -std::numbers::pi / 2
                                                             : pick < 0.6 ? 0.0
                                                                          : uniform(rng, -3.0, 3.0);
    const double a = uniform(rng, 0, 1) < 0.3 ? 0.0 : uniform(rng, -0.5, 0.5);
    const double d = uniform(rng, 0, 1) < 0.3 ? 0.0 : uniform(rng, -0.5, 0.5);
    const double offset = uniform(rng, 0, 1) < 0.5 ? 0.0 : uniform(rng, -1, 1);
    robot::Joint j;
    j.name = "joint" + std::to_string(i + 1);
    const std::string n = std::to_string(i + 1), nprev = std::to_string(i);
    if (mdh) {
      j.pre = robot::rot_x(alpha) * robot::trans(a, 0, 0) * robot::rot_z(offset);
      j.post = robot::trans(0, 0, d);
      if (a != 0) r.lengths.push_back({"a" + nprev, i, false, 0});
      if (d != 0) r.lengths.push_back({"d" + n, i, true, 2});
    } else {
      j.pre = robot::rot_z(offset);
      j.post = robot::trans(a, 0, d) * robot::rot_x(alpha);
      if (a != 0) r.lengths.push_back({"a" + n, i, true, 0});
      if (d != 0) r.lengths.push_back({"d" + n, i, true, 2});
    }
    j.limits = {-2.5, 2.5, 2.0, 8.0, 100.0};
    r.joints.push_back(j);
    r.links.push_back(random_link(i, rng));
  }
  robot::validate(r);
  return r;
}

void randomize_inertia(robot::RobotDescription& r, std::mt19937_64& rng) {
  for (int i = 0; i < r.dof(); ++i) r.links[static_cast<std::size_t>(i)] = random_link(i, rng);
}

}  // namespace tauguard::test
