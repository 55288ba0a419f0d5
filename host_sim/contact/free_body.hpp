// The struck body part as a free mass behind the region's spring: the two-body model of a
// transient contact in ISO/TS 15066:2016 Annex A (effective mass m_H and spring constant K
// of Table A.3). Unlike PlaneObstacle, the surface gives way: the body part (mass m_H,
// moving along the plane's normal only) is pushed away by the contact force, so a strike
// ends by itself, as when a free arm is hit. With D = 0 and a robot point much heavier than
// m_H, a strike at speed v lasts pi sqrt(m_H / K), peaks at v sqrt(K m_H) and sends the body
// off at 2 v (the test checks these).
//
// The body state advances only in advance() (velocity Verlet in substeps of at most
// 0.1 ms, the robot point moving linearly back from its given position over the step), so
// force() stays a pure function of the current state and may be called at trial states.
#pragma once

#include "tauguard/host_sim/contact/obstacle.hpp"

namespace tauguard::sim {

class FreeBodyContact final : public ContactModel {
 public:
  // surface: the body's surface at rest (point, outward normal towards the robot, K, D, and
  // the window in which the body is there). Throws std::invalid_argument on a bad mass.
  FreeBodyContact(std::string name, ContactSite site, PlaneObstacleSpec surface, double body_mass_kg);

  Eigen::Vector3d force(double t, const Eigen::Vector3d& point_position,
                        const Eigen::Vector3d& point_velocity) const override;
  void advance(double t, const Eigen::Vector3d& point_position, const Eigen::Vector3d& point_velocity) override;

  double displacement() const { return x_; }  // m, of the body away from the robot (along -normal)
  double velocity() const { return xd_; }     // m/s
  const PlaneObstacleSpec& surface() const { return surface_.spec(); }

 private:
  double magnitude(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v, double x, double xd) const;
  PlaneObstacle surface_;  // the rest surface: its penetration is the robot's depth before the body moved
  double mass_;
  double x_ = 0, xd_ = 0;
  double last_t_ = 0;
  bool started_ = false;
};

}  // namespace tauguard::sim
