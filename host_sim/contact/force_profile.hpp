// Scheduled forces at a point of a link, independent of where the robot is: a push by a
// person or a test rig, with a known shape so that detection delays can be measured against
// an exact onset. The direction is fixed in the base frame; the magnitude follows one of:
//
//   impulse: half-sine  F(t) = peak sin(pi (t - t0) / duration) on [t0, t0 + duration]
//   ramp:    linear rise to peak over `rise`, hold for `hold`, linear fall over `fall`
//   clamp:   linear rise to peak over `rise`, hold until `release`, then zero at once (the
//            clamp opens; a gradual release is a ramp)
//
// All are zero before t0 and after their end.
#pragma once

#include "tauguard/host_sim/contact/contact_model.hpp"

namespace tauguard::sim {

class ForceProfile final : public ContactModel {
 public:
  enum class Shape { impulse, ramp, clamp };

  // Factories; each throws std::invalid_argument naming the wrong argument and value.
  static ForceProfile impulse(std::string name, ContactSite site, const Eigen::Vector3d& direction, double peak_n,
                              double duration_s, double t_start);
  static ForceProfile ramp(std::string name, ContactSite site, const Eigen::Vector3d& direction, double peak_n,
                           double rise_s, double hold_s, double fall_s, double t_start);
  static ForceProfile clamp(std::string name, ContactSite site, const Eigen::Vector3d& direction, double peak_n,
                            double rise_s, double t_start, double t_release);

  Eigen::Vector3d force(double t, const Eigen::Vector3d& point_position,
                        const Eigen::Vector3d& point_velocity) const override;
  double magnitude(double t) const;  // N, >= 0

  Shape shape() const { return shape_; }
  double peak() const { return peak_; }            // N
  double t_start() const { return t0_; }           // s
  double t_end() const;                            // s: the force is zero from here on
  const Eigen::Vector3d& direction() const { return direction_; }  // unit

 private:
  ForceProfile(std::string name, ContactSite site, Shape shape, const Eigen::Vector3d& direction, double peak,
               double t0, double a, double b, double c);
  Shape shape_;
  Eigen::Vector3d direction_;
  double peak_, t0_;
  // impulse: a = duration. ramp: a = rise, b = hold, c = fall. clamp: a = rise, b = release time.
  double a_, b_, c_;
};

}  // namespace tauguard::sim
