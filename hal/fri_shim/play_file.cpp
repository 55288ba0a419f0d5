#include "tauguard/hal/fri_shim/play_file.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "tauguard/formats/trajectory/trajectory_file.hpp"
#include "tauguard/formats/robot/load.hpp"

namespace tauguard::fri {

PlayTable load_play_table(const std::string& trajectory_file, const std::string& robot_file, double period_s,
                          const PlausibleRanges& ranges) {
  if (!(period_s > 0)) throw std::invalid_argument("--play-period: must be > 0");
  // YAML descriptions only: the shim links no URDF reader (urdfdom); tauguard-gen reads URDF.
  if (robot_file.size() >= 5 && robot_file.substr(robot_file.size() - 5) == ".urdf") {
    throw std::invalid_argument(robot_file + ": the FRI shim reads tauguard YAML robot descriptions (robots/lwr4.yaml), not URDF");
  }
  const robot::RobotDescription robot = robot::load_yaml(robot_file);
  if (robot.dof() != kJoints) {
    throw std::invalid_argument(robot_file + ": " + std::to_string(robot.dof()) + " joints; FRI carries " +
                                std::to_string(kJoints));
  }
  const auto trajectory = sim::load_trajectory(trajectory_file, robot);
  PlayTable t;
  t.file = trajectory_file;
  t.period_s = period_s;
  const auto samples = static_cast<long>(std::ceil(trajectory->duration() / period_s)) + 1;
  if (samples > 100'000'000L) throw std::invalid_argument(trajectory_file + ": longer than the shim plays");
  t.q.reserve(static_cast<std::size_t>(samples));
  for (long k = 0; k < samples; ++k) {
    const double time = static_cast<double>(k) * period_s;
    const sim::Reference r = trajectory->at(time);
    std::array<float, kJoints> q{};
    for (int j = 0; j < kJoints; ++j) {
      const double vmax = robot.joints[static_cast<std::size_t>(j)].limits.velocity;
      if (!(r.q[j] >= ranges.position_min[j] && r.q[j] <= ranges.position_max[j]) || !(std::fabs(r.qd[j]) <= vmax)) {
        char what[200];
        std::snprintf(what, sizeof what, ": t = %.3f s: joint %d at %.6g rad, %.6g rad/s: outside [%.6g, %.6g] rad or |qd| <= %.6g",
                      time, j + 1, r.q[j], r.qd[j], static_cast<double>(ranges.position_min[j]),
                      static_cast<double>(ranges.position_max[j]), vmax);
        throw std::invalid_argument(trajectory_file + what);
      }
      q[static_cast<std::size_t>(j)] = static_cast<float>(r.q[j]);
    }
    t.q.push_back(q);
  }
  return t;
}

}  // namespace tauguard::fri
