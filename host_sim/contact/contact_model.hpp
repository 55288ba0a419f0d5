// What every contact (collision) model answers: the force ON the robot at its contact point,
// in base coordinates, from the time and the point's position and velocity (base frame, m
// and m/s). The scene computes the point from the model's site (a link and a point in that
// link's frame) and maps the force to joint torques with the point's Jacobian, J^T F.
//
// Ground truth: a model is in contact whenever its force magnitude exceeds the contact
// threshold; the scene feeds |F| to a ContactRecorder to get contact intervals and peaks.
#pragma once

#include <Eigen/Dense>
#include <string>

namespace tauguard::sim {

// 1 mN: far below any force the detector could see, above the rounding of a zero force.
inline constexpr double kContactThresholdN = 1e-3;

struct ContactSite {
  int link = 0;                                     // 0-based link index (links[i] moves with joint i)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // in the link's frame, m
};

class ContactModel {
 public:
  ContactModel(std::string name, ContactSite site) : name_(std::move(name)), site_(std::move(site)) {}
  virtual ~ContactModel() = default;

  // N, base frame, acting on the robot.
  virtual Eigen::Vector3d force(double t, const Eigen::Vector3d& point_position,
                                const Eigen::Vector3d& point_velocity) const = 0;

  // Models with state of their own (FreeBodyContact's moving body) advance it to time t
  // here, given the contact point's position and velocity at t; the scene calls it once per
  // control cycle, after the plant has moved. Stateless models ignore it, and force() never
  // changes state, so a plant integrator may evaluate force() at trial states freely.
  virtual void advance(double /*t*/, const Eigen::Vector3d& /*point_position*/,
                       const Eigen::Vector3d& /*point_velocity*/) {}

  bool in_contact(const Eigen::Vector3d& force) const { return force.norm() > kContactThresholdN; }
  const std::string& name() const { return name_; }
  const ContactSite& site() const { return site_; }

 private:
  std::string name_;
  ContactSite site_;
};

}  // namespace tauguard::sim
