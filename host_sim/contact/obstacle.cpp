#include "tauguard/host_sim/contact/obstacle.hpp"

#include <cmath>
#include <stdexcept>

#include "tauguard/formats/common/text.hpp"

namespace tauguard::sim {

PlaneObstacle::PlaneObstacle(std::string name, ContactSite site, PlaneObstacleSpec spec)
    : ContactModel(std::move(name), std::move(site)), spec_(std::move(spec)) {
  const std::string who = "PlaneObstacle '" + this->name() + "': ";
  if (!spec_.point.allFinite()) throw std::invalid_argument(who + "point is not finite");
  const double len = spec_.normal.norm();
  if (!(len > 1e-12) || !std::isfinite(len))
    throw std::invalid_argument(who + "normal has length " + format_number(len) + " (needs a direction)");
  spec_.normal /= len;
  if (!(spec_.stiffness > 0) || !std::isfinite(spec_.stiffness))
    throw std::invalid_argument(who + "stiffness = " + format_number(spec_.stiffness) + " N/m must be positive");
  if (!(spec_.damping >= 0) || !std::isfinite(spec_.damping))
    throw std::invalid_argument(who + "damping = " + format_number(spec_.damping) + " N s/m must be >= 0");
  if (std::isnan(spec_.t_start) || std::isnan(spec_.t_end) || !(spec_.t_end > spec_.t_start))
    throw std::invalid_argument(who + "t_end = " + format_number(spec_.t_end) + " s is not after t_start = " +
                                format_number(spec_.t_start) + " s");
  if (this->site().link < 0)
    throw std::invalid_argument(who + "site.link = " + std::to_string(this->site().link) + " is negative");
}

double PlaneObstacle::penetration(const Eigen::Vector3d& p) const { return (spec_.point - p).dot(spec_.normal); }

Eigen::Vector3d PlaneObstacle::force(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v) const {
  if (!present(t)) return Eigen::Vector3d::Zero();
  const double d = penetration(p);
  if (!(d > 0)) return Eigen::Vector3d::Zero();
  const double rate = -v.dot(spec_.normal);
  const double magnitude = spec_.stiffness * d + spec_.damping * rate;
  return magnitude > 0 ? Eigen::Vector3d(magnitude * spec_.normal) : Eigen::Vector3d::Zero();
}

double damping_for_ratio(double stiffness_n_per_m, double mass_kg, double damping_ratio) {
  if (!(stiffness_n_per_m > 0) || !(mass_kg > 0) || !(damping_ratio >= 0))
    throw std::invalid_argument("damping_for_ratio: stiffness = " + format_number(stiffness_n_per_m) + " N/m, mass = " +
                                format_number(mass_kg) + " kg, ratio = " + format_number(damping_ratio) +
                                " (need K > 0, m > 0, ratio >= 0)");
  return 2.0 * damping_ratio * std::sqrt(stiffness_n_per_m * mass_kg);
}

PlaneObstacleSpec body_region_plane(const BodyRegion& region, const Eigen::Vector3d& point,
                                    const Eigen::Vector3d& normal, double damping_ratio, double t_start,
                                    double t_end) {
  PlaneObstacleSpec s;
  s.point = point;
  s.normal = normal;
  s.stiffness = region.stiffness_n_per_m();
  s.damping = damping_for_ratio(s.stiffness, region.effective_mass_kg, damping_ratio);
  s.t_start = t_start;
  s.t_end = t_end;
  return s;
}

}  // namespace tauguard::sim
