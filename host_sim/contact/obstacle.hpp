// A fixed obstacle in the workspace as a half-space behind a plane, with a body region's
// spring and a damper in its surface: the robot hitting (or pressing into) a person standing
// still. With t_start / t_end the obstacle exists only in [t_start, t_end), so a strike can
// be scheduled on a trajectory that passes through the plane.
//
// Penetration d = (p0 - p) . n (n the outward normal, p0 a point of the surface) and its rate
// d' = -v . n. While d > 0 the force on the robot is n max(0, K d + D d'): it pushes the robot
// out along the normal and never pulls (a retreating robot with D d' < -K d feels zero, not
// a sticky surface). No friction along the surface.
#pragma once

#include <limits>

#include "tauguard/host_sim/contact/body_regions.hpp"
#include "tauguard/host_sim/contact/contact_model.hpp"

namespace tauguard::sim {

struct PlaneObstacleSpec {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // on the surface, base frame, m
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // outward (towards the robot), normalised on use
  double stiffness = 0;  // K, N/m, > 0
  double damping = 0;    // D, N s/m, >= 0
  double t_start = -std::numeric_limits<double>::infinity();  // s
  double t_end = std::numeric_limits<double>::infinity();     // s, > t_start
};

class PlaneObstacle final : public ContactModel {
 public:
  // Throws std::invalid_argument naming the wrong field.
  PlaneObstacle(std::string name, ContactSite site, PlaneObstacleSpec spec);

  Eigen::Vector3d force(double t, const Eigen::Vector3d& point_position,
                        const Eigen::Vector3d& point_velocity) const override;

  bool present(double t) const { return t >= spec_.t_start && t < spec_.t_end; }
  double penetration(const Eigen::Vector3d& point_position) const;  // m, > 0 inside
  const PlaneObstacleSpec& spec() const { return spec_; }

 private:
  PlaneObstacleSpec spec_;
};

// D = 2 zeta sqrt(K m): the damping that gives the mass m on the spring K the damping ratio
// zeta. Used with a body region's effective mass: the damping of the region's own mode, a
// modelling choice (ISO/TS 15066 gives no damping).
double damping_for_ratio(double stiffness_n_per_m, double mass_kg, double damping_ratio);

// The plane with the region's K (Table A.3, converted to N/m) and D from damping_ratio and
// the region's effective mass.
PlaneObstacleSpec body_region_plane(const BodyRegion& region, const Eigen::Vector3d& point,
                                    const Eigen::Vector3d& normal, double damping_ratio,
                                    double t_start = -std::numeric_limits<double>::infinity(),
                                    double t_end = std::numeric_limits<double>::infinity());

}  // namespace tauguard::sim
