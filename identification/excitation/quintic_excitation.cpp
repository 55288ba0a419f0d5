#include "tauguard/identification/excitation/quintic_excitation.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace tauguard::identification {

std::vector<robot::JointLimits> model_limits(const RobotModel& robot) {
  std::vector<robot::JointLimits> l(static_cast<std::size_t>(robot.dof));
  for (std::size_t j = 0; j < l.size(); ++j) {
    l[j].position_min = robot.position_min[j];
    l[j].position_max = robot.position_max[j];
    l[j].velocity = robot.velocity_limit[j];
    l[j].acceleration = robot.acceleration_limit[j];
    l[j].torque = robot.torque_limit[j];
  }
  return l;
}

QuinticSearchResult search_quintic_excitation(const RobotModel& robot, const ColumnLayout& layout, const QuinticSearch& s) {
  QuinticSearchResult r;
  const auto limits = model_limits(robot);
  sim::RandomQuinticOptions o;
  o.duration = s.duration_s;
  o.margin = s.margin_rad;
  o.speed_fraction = s.speed_fraction;
  o.start = sim::Vec::Zero(robot.dof);
  // Start in the middle of every range (zero is outside some of the PUMA's shrunk ranges).
  for (int j = 0; j < robot.dof; ++j) o.start[j] = 0.5 * (robot.position_min[j] + robot.position_max[j]);
  o.moving_joints = s.joints;
  if (o.moving_joints.empty()) {
    for (int j = 0; j < robot.dof; ++j) o.moving_joints.push_back(j);
  }
  for (int k = 0; k < s.candidates; ++k) {
    o.seed = s.first_seed + static_cast<std::uint64_t>(k);
    const sim::RandomQuinticTrajectory t(limits, o);
    r.candidates.push_back({o.seed, excitation_quality(robot, layout, t, s.sample_dt)});
    if (r.candidates.back().quality.condition_number < r.candidates[r.best].quality.condition_number) r.best = r.candidates.size() - 1;
  }
  r.options = o;
  r.options.seed = r.candidates[r.best].seed;
  return r;
}

std::string quintic_trajectory_file(const RobotModel& robot, const QuinticSearchResult& r) {
  std::ostringstream c;
  c.precision(17);
  c << "Excitation for identification (tauguard-excitation): random quintics, seed " << r.options.seed << " the best of "
    << r.candidates.size() << " by the condition number of the column-scaled regressor ("
    << r.candidates[r.best].quality.condition_number << ").";
  return sim::random_quintic_file(robot.name, robot.dof, r.options, c.str());
}

}  // namespace tauguard::identification
