// load(): a description by its file's extension. Beside the URDF reader (tauguard_robot_urdf),
// so that a program that reads YAML descriptions only links no urdfdom.
#include "tauguard/formats/robot/load.hpp"

namespace tauguard::robot {

RobotDescription load(const std::string& path) {
  if (path.size() >= 5 && path.substr(path.size() - 5) == ".urdf") return load_urdf(path);
  return load_yaml(path);
}

}  // namespace tauguard::robot
