#include "tauguard/host_sim/contact/free_body.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tauguard::sim {

FreeBodyContact::FreeBodyContact(std::string name, ContactSite site, PlaneObstacleSpec surface, double body_mass_kg)
    : ContactModel(name, site), surface_(name, site, std::move(surface)), mass_(body_mass_kg) {
  if (!(mass_ > 0) || !std::isfinite(mass_)) {
    std::ostringstream m;
    m << "FreeBodyContact '" << this->name() << "': body mass = " << mass_ << " kg must be positive";
    throw std::invalid_argument(m.str());
  }
}

double FreeBodyContact::magnitude(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v, double x,
                                  double xd) const {
  if (!surface_.present(t)) return 0.0;
  const auto& s = surface_.spec();
  const double d = surface_.penetration(p) - x;  // the surface has moved x away from the robot
  if (!(d > 0)) return 0.0;
  const double rate = -v.dot(s.normal) - xd;
  return std::max(0.0, s.stiffness * d + s.damping * rate);
}

Eigen::Vector3d FreeBodyContact::force(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v) const {
  return magnitude(t, p, v, x_, xd_) * surface_.spec().normal;
}

void FreeBodyContact::advance(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  if (!std::isfinite(t)) throw std::invalid_argument("FreeBodyContact '" + name() + "': advance to a non-finite time");
  if (!started_ || t <= last_t_) {  // the first call only sets the clock; time never goes back
    started_ = true;
    last_t_ = std::max(last_t_, t);
    return;
  }
  const double dt = t - last_t_;
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / 1e-4)));
  const double h = dt / steps;
  // Velocity Verlet (second order: the peak force of a strike within 1e-4 of the closed
  // form, where first-order Euler is off by a percent). The reaction pushes the body away.
  auto accel = [&](double s, double x, double xd) { return magnitude(s, p - v * (t - s), v, x, xd) / mass_; };
  double a = accel(last_t_, x_, xd_);
  for (int k = 1; k <= steps; ++k) {
    const double s = last_t_ + k * h;
    x_ += h * xd_ + 0.5 * h * h * a;
    // The damper makes the new acceleration depend on the new velocity: predict it with the
    // old acceleration, then correct.
    const double a_next = accel(s, x_, xd_ + h * a);
    xd_ += 0.5 * h * (a + a_next);
    a = a_next;
  }
  last_t_ = t;
}

}  // namespace tauguard::sim
