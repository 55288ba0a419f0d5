#include "tauguard/host_sim/plant/plant.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace tauguard::sim {

namespace {

[[noreturn]] void bad_option(const std::string& field, double value, const char* rule) {
  throw std::invalid_argument("PlantOptions." + field + " = " + std::to_string(value) + " " + rule);
}

void validate(const robot::RobotDescription& truth, const PlantOptions& o) {
  if (!(o.control_period_s > 0) || !std::isfinite(o.control_period_s)) {
    bad_option("control_period_s", o.control_period_s, "must be finite and > 0 (seconds)");
  }
  if (o.substeps < 1) bad_option("substeps", o.substeps, "must be >= 1");
  const double cpr = o.sensors.encoder.counts_per_revolution;
  if (!(cpr >= 0) || !std::isfinite(cpr)) {
    bad_option("sensors.encoder.counts_per_revolution", cpr, "must be finite and >= 0 (0: no quantisation)");
  }
  const int n = truth.dof();
  if (o.flexible) {
    const FlexibleJoints& f = *o.flexible;
    auto check = [&](const Vec& v, const char* name, bool zero_ok) {
      if (v.size() != n) {
        throw std::invalid_argument(std::string("PlantOptions.flexible.") + name + " has size " +
                                    std::to_string(v.size()) + ", expected " + std::to_string(n));
      }
      for (int i = 0; i < n; ++i) {
        if (!std::isfinite(v(i)) || v(i) < 0 || (!zero_ok && v(i) == 0)) {
          bad_option(std::string("flexible.") + name + "[" + std::to_string(i) + "]", v(i),
                     zero_ok ? "must be finite and >= 0" : "must be finite and > 0");
        }
      }
    };
    check(f.stiffness, "stiffness", false);
    check(f.damping, "damping", true);
    check(f.motor_inertia, "motor_inertia", false);
  }
}

// The rigid body the integrator uses: with the description's rotor inertia when rigid
// (theta = q: rotor and link accelerate together), without it when the motor is a separate
// body of inertia B.
robot::RobotDescription body_description(const robot::RobotDescription& truth, const PlantOptions& o) {
  robot::RobotDescription d = truth;
  if (o.flexible) {
    for (auto& l : d.links) l.rotor_inertia = 0;
  }
  return d;
}

// Largest (M^-1)_ii over q = 0 and 64 fixed pseudo-random configurations within the
// position limits: the smallest effective inertia joint i's friction acts on.
Vec max_inverse_inertia(const RigidBody& body, const robot::RobotDescription& truth) {
  const int n = body.dof();
  Vec worst = Vec::Zero(n);
  std::mt19937_64 rng(20130101);
  for (int k = 0; k <= 64; ++k) {
    Vec q = Vec::Zero(n);
    if (k > 0) {
      for (int i = 0; i < n; ++i) {
        const auto& l = truth.joints[static_cast<std::size_t>(i)].limits;
        const double lo = l.position_max > l.position_min ? l.position_min : -std::numbers::pi;
        const double hi = l.position_max > l.position_min ? l.position_max : std::numbers::pi;
        q(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
    }
    const Mat Minv = body.mass_matrix(q).inverse();
    worst = worst.cwiseMax(Minv.diagonal());
  }
  return worst;
}

}  // namespace

RigidBody Plant::make_model(const robot::RobotDescription& truth, const PlantOptions& o) {
  validate(truth, o);
  return RigidBody(body_description(truth, o));
}

Plant::Plant(const robot::RobotDescription& truth, PlantOptions options)
    : options_(std::move(options)),
      model_(make_model(truth, options_)),
      friction_(truth, options_.friction),
      motor_(truth, options_.sensors.motor),
      torque_sensor_(truth.dof(), options_.sensors.torque_sensor),
      flexible_(options_.flexible.has_value()),
      h_(options_.control_period_s / options_.substeps) {
  const int n = truth.dof();
  link_coulomb_ = per_joint(options_.link_coulomb, n, 0.0, "PlantOptions.link_coulomb");
  rotor_inertia_ = Vec::Zero(n);
  if (flexible_) {
    K_ = options_.flexible->stiffness;
    D_ = options_.flexible->damping;
    B_ = options_.flexible->motor_inertia;
  } else {
    for (int i = 0; i < n; ++i) rotor_inertia_(i) = truth.links[static_cast<std::size_t>(i)].rotor_inertia;
  }

  // Stability of the Coulomb tanh under explicit RK4: near qd = 0 the friction is a damper
  // of slope C / v_eps on an effective inertia 1 / (M^-1)_ii, a real eigenvalue
  // -C (M^-1)_ii / v_eps. Keeping h C (M^-1)_ii / v_eps <= 1 (RK4's real-axis limit is
  // 2.79, the margin covers the coupling between joints) gives v_eps >= C (M^-1)_ii h.
  // The LWR's wrist (no rotor inertia in its description, link 7 ~1e-4 kg m^2) needs this.
  const Vec minv = max_inverse_inertia(model_, truth);
  if (friction_.enabled()) {
    for (int i = 0; i < n; ++i) {
      const auto& f = truth.joints[static_cast<std::size_t>(i)].friction;
      // LuGre and the sigmoid have no tanh to regularise.
      const bool smooth = friction_.is_lugre(i) || friction_.is_sigmoid(i);
      const double c_motor = smooth ? 0.0 : std::max(f.coulomb_pos, -f.coulomb_neg);
      double need = 0;
      if (flexible_) {
        need = std::max(c_motor * h_ / B_(i), link_coulomb_(i) * minv(i) * h_);
      } else {
        need = (c_motor + link_coulomb_(i)) * minv(i) * h_;
      }
      friction_.raise_coulomb_velocity_eps(i, need);
    }
  }
  check_stability(truth, minv);
  reset(Vec::Zero(n), Vec::Zero(n));
}

// The modes that could make explicit RK4 at the sub-step h diverge, each compared with
// RK4's stability limits (real axis -2.79 / h, imaginary axis +-2.83 / h, used with a
// margin as 2.5 and 2.0): a clear error naming the sub-step count that would do, instead
// of a NaN state later.
void Plant::check_stability(const robot::RobotDescription& truth, const Vec& minv) const {
  const int n = dof();
  auto require = [&](int joint, const char* mode, double rate, double limit) {
    if (rate * h_ <= limit) return;
    const int need = static_cast<int>(std::ceil(options_.control_period_s * rate / limit));
    throw std::invalid_argument("PlantOptions.substeps = " + std::to_string(options_.substeps) + " gives a sub-step of " +
                                std::to_string(h_ * 1e3) + " ms, too long for joint " + std::to_string(joint + 1) +
                                "'s " + mode + " (" + std::to_string(rate) + " 1/s): RK4 needs substeps >= " +
                                std::to_string(need));
  };
  for (int i = 0; i < n; ++i) {
    // The inverse inertia the joint's friction and spring act on.
    const double motor_minv = flexible_ ? 1.0 / B_(i) : minv(i);
    if (flexible_) {
      require(i, "joint spring K sqrt((M^-1)_ii + 1/B)", std::sqrt(K_(i) * (minv(i) + 1.0 / B_(i))), 2.0);
      require(i, "joint damping D ((M^-1)_ii + 1/B)", D_(i) * (minv(i) + 1.0 / B_(i)), 2.5);
    }
    if (friction_.enabled() && friction_.is_lugre(i)) {
      const robot::LuGre& p = friction_.lugre(i);
      const double vmax = truth.joints[static_cast<std::size_t>(i)].limits.velocity;
      // s(v) >= F_c, so sigma0 vmax / F_c bounds the bristle relaxation rate up to the limit.
      if (vmax > 0) require(i, "LuGre bristle relaxation at the velocity limit", p.sigma0 * vmax / p.coulomb, 2.5);
      require(i, "LuGre bristle stiffness sqrt(sigma0 / inertia)", std::sqrt(p.sigma0 * motor_minv), 2.0);
      require(i, "LuGre bristle damping (sigma1 + sigma2) / inertia", (p.sigma1 + p.sigma2) * motor_minv, 2.5);
    }
    if (friction_.enabled() && friction_.is_sigmoid(i)) {
      // Near its centre the sigmoid is a damper of slope phi1 phi2 / 4 on the joint's inertia.
      require(i, "sigmoid friction slope phi1 phi2 / 4 / inertia", friction_.max_slope(i) * motor_minv, 2.5);
    }
  }
}

void Plant::check_state(const Vec& v, const char* name) const {
  if (v.size() != dof()) {
    throw std::invalid_argument(std::string("Plant: ") + name + " has size " + std::to_string(v.size()) +
                                ", expected " + std::to_string(dof()));
  }
  for (int i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) {
      throw std::invalid_argument(std::string("Plant: ") + name + "[" + std::to_string(i) + "] = " +
                                  std::to_string(v(i)) + " is not finite");
    }
  }
}

void Plant::reset(const Vec& q0, const Vec& qd0) {
  check_state(q0, "q0");
  check_state(qd0, "qd0");
  const int n = dof();
  t_ = 0;
  q_ = q0;
  qd_ = qd0;
  z_ = Vec::Zero(n);
  theta_ = q0;
  theta_d_ = qd0;
  tau_m_ = Vec::Zero(n);
  tau_ext_mean_ = Vec::Zero(n);
  motor_.reset();
  Derivative d;
  Outputs out;
  derivative(t_, State{q_, qd_, z_, theta_, theta_d_}, nullptr, d, out);
  qdd_ = out.qdd;
  tau_J_ = out.tau_J;
  tau_sensed_ = out.tau_sensed;
  tau_ext_end_ = out.tau_ext;
  torque_sensor_.reset(tau_sensed_);
  sample_measurement();
}

void Plant::derivative(double t, const State& s, ExternalTorque* ext, Derivative& d, Outputs& out) const {
  const int n = dof();
  Vec tau_f, zdot;
  // The description's friction acts on the motor: at qd when rigid, at theta_d when flexible.
  friction_.evaluate(flexible_ ? s.theta_d : s.qd, s.z, tau_f, zdot);
  Vec tau_fL(n);
  for (int i = 0; i < n; ++i) {
    tau_fL(i) = link_coulomb_(i) == 0
                    ? 0.0
                    : coulomb_regularised(link_coulomb_(i), -link_coulomb_(i), s.qd(i), friction_.coulomb_velocity_eps(i));
  }
  if (!friction_.enabled()) tau_fL.setZero();
  if (ext != nullptr) {
    out.tau_ext = ext->joint_torque(t, s.q, s.qd);
    if (out.tau_ext.size() != n) {
      throw std::invalid_argument("Plant: ExternalTorque::joint_torque returned size " +
                                  std::to_string(out.tau_ext.size()) + ", expected " + std::to_string(n));
    }
  } else {
    out.tau_ext.setZero(n);
  }
  d.qd = s.qd;
  d.zdot = zdot;
  if (flexible_) {
    const Vec spring = K_.cwiseProduct(s.theta - s.q);
    out.tau_J = spring + D_.cwiseProduct(s.theta_d - s.qd);
    out.tau_sensed = options_.flexible->sensor == FlexibleJoints::Sensor::kSpring ? spring : out.tau_J;
    out.qdd = model_.forward_dynamics(s.q, s.qd, out.tau_J - tau_fL + out.tau_ext);
    d.theta_d = s.theta_d;
    d.theta_dd = (tau_m_ - out.tau_J - tau_f).cwiseQuotient(B_);
  } else {
    out.qdd = model_.forward_dynamics(s.q, s.qd, tau_m_ - tau_f - tau_fL + out.tau_ext);
    // The sensor sits between the rotor (with its inertia and friction) and the link.
    out.tau_J = tau_m_ - rotor_inertia_.cwiseProduct(out.qdd) - tau_f;
    out.tau_sensed = out.tau_J;
    d.theta_d = s.qd;
    d.theta_dd = out.qdd;
  }
  d.qdd = out.qdd;
}

void Plant::step(const Vec& tau_command, ExternalTorque* ext) {
  tau_m_ = motor_.deliver(tau_command);
  const int n = dof();
  Vec ext_integral = Vec::Zero(n);
  State s{q_, qd_, z_, theta_, theta_d_};
  Derivative k1, k2, k3, k4;
  Outputs o1, o2, o3, o4;
  auto advance = [](const State& x, const Derivative& k, double a) {
    return State{x.q + a * k.qd, x.qd + a * k.qdd, x.z + a * k.zdot, x.theta + a * k.theta_d,
                 x.theta_d + a * k.theta_dd};
  };
  for (int k = 0; k < options_.substeps; ++k) {
    // Times from the step index, not by accumulation, so that t stays exact over long runs.
    const double t0 = t_ + k * h_;
    derivative(t0, s, ext, k1, o1);
    derivative(t0 + 0.5 * h_, advance(s, k1, 0.5 * h_), ext, k2, o2);
    derivative(t0 + 0.5 * h_, advance(s, k2, 0.5 * h_), ext, k3, o3);
    derivative(t0 + h_, advance(s, k3, h_), ext, k4, o4);
    const double w = h_ / 6.0;
    s.q += w * (k1.qd + 2 * k2.qd + 2 * k3.qd + k4.qd);
    s.qd += w * (k1.qdd + 2 * k2.qdd + 2 * k3.qdd + k4.qdd);
    s.z += w * (k1.zdot + 2 * k2.zdot + 2 * k3.zdot + k4.zdot);
    if (flexible_) {
      s.theta += w * (k1.theta_d + 2 * k2.theta_d + 2 * k3.theta_d + k4.theta_d);
      s.theta_d += w * (k1.theta_dd + 2 * k2.theta_dd + 2 * k3.theta_dd + k4.theta_dd);
    } else {
      s.theta = s.q;
      s.theta_d = s.qd;
    }
    ext_integral += w * (o1.tau_ext + 2 * o2.tau_ext + 2 * o3.tau_ext + o4.tau_ext);
  }
  t_ += options_.control_period_s;
  q_ = s.q;
  qd_ = s.qd;
  z_ = s.z;
  theta_ = s.theta;
  theta_d_ = s.theta_d;
  tau_ext_mean_ = ext_integral / options_.control_period_s;
  // The end-of-period outputs at the new state (one more evaluation, same held command).
  Derivative d;
  Outputs out;
  derivative(t_, s, ext, d, out);
  qdd_ = out.qdd;
  tau_J_ = out.tau_J;
  tau_sensed_ = out.tau_sensed;
  tau_ext_end_ = out.tau_ext;
  sample_measurement();
}

void Plant::sample_measurement() {
  const double cpr = options_.sensors.encoder.counts_per_revolution;
  const int n = dof();
  measurement_.t = t_;
  measurement_.q_encoder.resize(n);
  for (int i = 0; i < n; ++i) measurement_.q_encoder(i) = quantise_angle(q_(i), cpr);
  measurement_.tau_m = motor_.measure(tau_m_);
  if (torque_sensor_.enabled()) {
    measurement_.tau_s = torque_sensor_.read(tau_sensed_);
  } else {
    measurement_.tau_s.reset();
  }
  if (flexible_) {
    Vec th(n);
    for (int i = 0; i < n; ++i) th(i) = quantise_angle(theta_(i), cpr);
    measurement_.theta_encoder = th;
  } else {
    measurement_.theta_encoder.reset();
  }
}

double Plant::energy() const {
  double E = model_.kinetic_energy(q_, qd_) + model_.potential_energy(q_);
  if (flexible_) {
    const Vec dq = theta_ - q_;
    E += 0.5 * B_.dot(theta_d_.cwiseProduct(theta_d_)) + 0.5 * K_.dot(dq.cwiseProduct(dq));
  }
  return E;
}

}  // namespace tauguard::sim
