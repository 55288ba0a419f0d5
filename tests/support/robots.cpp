#include "support/robots.hpp"

#include "tauguard/formats/robot/load.hpp"

namespace tauguard::test {

std::string source_path(const std::string& relative) { return std::string(TAUGUARD_SOURCE_DIR) + "/" + relative; }
std::string generated_robot_path(const std::string& relative) {
  return std::string(TAUGUARD_GENERATED_ROBOTS_DIR) + "/" + relative;
}

robot::RobotDescription shipped_robot(const std::string& name) {
  return robot::load_yaml(source_path("robots/" + name + ".yaml"));
}

robot::RobotDescription without_known_zeros(const robot::RobotDescription& r) {
  robot::RobotDescription out = r;
  const Eigen::VectorXd theta = r.classical_parameters();
  for (int i = 0; i < r.dof(); ++i) {
    auto th = [&](int p) { return theta(robot::kParamsPerLink * i + p); };
    robot::Link& l = out.links[static_cast<std::size_t>(i)];
    l.mass = th(robot::M);
    const Eigen::Vector3d h(th(robot::MX), th(robot::MY), th(robot::MZ));
    l.com = l.mass > 0 ? Eigen::Vector3d(h / l.mass) : Eigen::Vector3d::Zero();
    Eigen::Matrix3d I;
    I << th(robot::XX), th(robot::XY), th(robot::XZ), th(robot::XY), th(robot::YY), th(robot::YZ), th(robot::XZ),
        th(robot::YZ), th(robot::ZZ);
    l.inertia_com = I - l.mass * (l.com.squaredNorm() * Eigen::Matrix3d::Identity() - l.com * l.com.transpose());
    l.rotor_inertia = th(robot::IA);
  }
  out.known_zero.clear();
  return out;
}

}  // namespace tauguard::test
