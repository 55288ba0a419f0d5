#include "tauguard/host_sim/contact/force_profile.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "tauguard/formats/common/text.hpp"

namespace tauguard::sim {

namespace {

void require(bool ok, const std::string& who, const std::string& what, double value, const char* rule) {
  if (!ok) throw std::invalid_argument(who + what + " = " + format_number(value) + " " + rule);
}

}  // namespace

ForceProfile::ForceProfile(std::string name, ContactSite site, Shape shape, const Eigen::Vector3d& direction,
                           double peak, double t0, double a, double b, double c)
    : ContactModel(std::move(name), std::move(site)), shape_(shape), peak_(peak), t0_(t0), a_(a), b_(b), c_(c) {
  const std::string who = "ForceProfile '" + this->name() + "': ";
  const double len = direction.norm();
  require(len > 1e-12 && std::isfinite(len), who, "|direction|", len, "must be positive (needs a direction)");
  direction_ = direction / len;
  require(peak > 0 && std::isfinite(peak), who, "peak", peak, "N must be positive");
  require(std::isfinite(t0), who, "t_start", t0, "s must be finite");
  require(this->site().link >= 0, who, "site.link", this->site().link, "must be >= 0");
}

ForceProfile ForceProfile::impulse(std::string name, ContactSite site, const Eigen::Vector3d& direction,
                                   double peak_n, double duration_s, double t_start) {
  require(duration_s > 0 && std::isfinite(duration_s), "ForceProfile '" + name + "': ", "duration", duration_s,
          "s must be positive");
  return ForceProfile(std::move(name), std::move(site), Shape::impulse, direction, peak_n, t_start, duration_s, 0, 0);
}

ForceProfile ForceProfile::ramp(std::string name, ContactSite site, const Eigen::Vector3d& direction, double peak_n,
                                double rise_s, double hold_s, double fall_s, double t_start) {
  const std::string who = "ForceProfile '" + name + "': ";
  require(rise_s > 0 && std::isfinite(rise_s), who, "rise", rise_s, "s must be positive");
  require(hold_s >= 0 && std::isfinite(hold_s), who, "hold", hold_s, "s must be >= 0");
  require(fall_s > 0 && std::isfinite(fall_s), who, "fall", fall_s, "s must be positive");
  return ForceProfile(std::move(name), std::move(site), Shape::ramp, direction, peak_n, t_start, rise_s, hold_s,
                      fall_s);
}

ForceProfile ForceProfile::clamp(std::string name, ContactSite site, const Eigen::Vector3d& direction, double peak_n,
                                 double rise_s, double t_start, double t_release) {
  const std::string who = "ForceProfile '" + name + "': ";
  require(rise_s > 0 && std::isfinite(rise_s), who, "rise", rise_s, "s must be positive");
  require(t_release >= t_start + rise_s && std::isfinite(t_release), who, "release", t_release,
          ("s must be finite and at or after t_start + rise = " + format_number(t_start + rise_s) + " s").c_str());
  return ForceProfile(std::move(name), std::move(site), Shape::clamp, direction, peak_n, t_start, rise_s, t_release,
                      0);
}

double ForceProfile::t_end() const {
  switch (shape_) {
    case Shape::impulse: return t0_ + a_;
    case Shape::ramp: return t0_ + a_ + b_ + c_;
    case Shape::clamp: return b_;
  }
  return t0_;  // unreachable: every shape is handled above
}

double ForceProfile::magnitude(double t) const {
  const double tau = t - t0_;
  if (!(tau > 0) || !(t < t_end())) return 0.0;  // also NaN
  switch (shape_) {
    case Shape::impulse: return peak_ * std::sin(std::numbers::pi * tau / a_);
    case Shape::ramp:
      if (tau < a_) return peak_ * tau / a_;
      if (tau < a_ + b_) return peak_;
      return peak_ * (1.0 - (tau - a_ - b_) / c_);
    case Shape::clamp: return tau < a_ ? peak_ * tau / a_ : peak_;
  }
  return 0.0;
}

Eigen::Vector3d ForceProfile::force(double t, const Eigen::Vector3d&, const Eigen::Vector3d&) const {
  return magnitude(t) * direction_;
}

}  // namespace tauguard::sim
