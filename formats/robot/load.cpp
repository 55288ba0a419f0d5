// load(): a description by its file's extension. Beside the URDF reader (tauguard_robot_urdf),
// so that a program that reads YAML descriptions only links no urdfdom.
#include "tauguard/formats/robot/load.hpp"

#include <filesystem>

namespace tauguard::robot {

std::string default_urdf_overrides_path(const std::string& urdf_path) {
  const std::string ext = ".urdf";
  if (urdf_path.size() <= ext.size() || urdf_path.compare(urdf_path.size() - ext.size(), ext.size(), ext) != 0) return "";
  return urdf_path.substr(0, urdf_path.size() - ext.size()) + "_urdf_overrides.yaml";
}

RobotDescription load(const std::string& path) {
  const std::string overrides = default_urdf_overrides_path(path);
  if (overrides.empty()) return load_yaml(path);
  // A URDF lacks what its overrides file gives (acceleration limits, the chain's ends): a
  // scene names the URDF alone, and the file beside it is taken, as a model band is.
  return load_urdf(path, std::filesystem::exists(overrides) ? overrides : std::string());
}

}  // namespace tauguard::robot
