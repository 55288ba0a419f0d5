// The detector's configuration in its own number format: Parameters (SI doubles) turned
// into signals and coefficients of the chosen arithmetic, with every derived constant of
// the discrete-time formulas computed once (docs/detector.md derives them):
//   phi_j        = exp(-K_I,j T)        pole of the first-order lag K_I/(s + K_I)
//   lag_input_j  = (1 - phi_j) / 2      weight of (x[k] + x[k-1]) in the lag
//   obs_p_gain_j = (1 - phi_j) / T      weight of p[k] - p[k-1] in the observer
// and the same over a gap of d periods (lost samples, 2 <= d <= kMaxBridgedGap): 1/(dT),
// phi_j^d, (1 - phi_j^d) / 2 and (1 - phi_j^d) / (dT).
// quantize() is constexpr: `inline constexpr auto kCfg = quantize<FixedArith>(kParams);`
// evaluates it in the compiler, so the fixed-point build contains only its integers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <tuple>

#include "detector/arith.hpp"
#include "detector/constexpr_exp.hpp"
#include "detector/families/all.hpp"
#include "detector/parameters.hpp"
#include "detector/sigmoid.hpp"

namespace tauguard::detector {

template <class Arith>
struct FrictionConfig {
  using S = typename Arith::Signal;
  using C = typename Arith::Coef;
  FrictionKind kind = FrictionKind::kNone;
  S coulomb_plus{}, coulomb_minus{}, deadband{};
  S minus_deadband{};  // -deadband, negated once (quantize_friction) rather than every cycle
  C viscous{};
  // LuGre in terms of the bristle force w = sigma0 z (N m), which keeps its resolution in
  // Q20 where z itself (~1e-5 rad) would not: implicit Euler step
  //   w+ = (w + T sigma0 qd) / (1 + |qd| a(|qd|)),  a(v) = T sigma0 / s(v),
  //   tau = damping (w+ - w) + w+ + sigma2 qd,       damping = sigma1 / (sigma0 T).
  C t_sigma0{}, damping{}, sigma2{}, inv_table_step{};
  S a_table[kLugreTableSize] = {};
  // Gaz et al.'s sigmoid (sigmoid.hpp).
  SigmoidConfig<Arith> sigmoid{};
};

template <class Arith>
struct VelocityTableConfig {
  using S = typename Arith::Signal;
  S model_error[kMaxVelocityBins] = {};
  S lower[kMaxVelocityBins] = {};
  S upper[kMaxVelocityBins] = {};
};

// The longest gap between fresh samples that the estimates step over exactly (a sequence
// jump of d = last + 2 .. last + kMaxBridgedGap: d - 1 samples lost). A longer or backward
// jump is stepped as one period. Either is a sequence-jump fault (docs/detector.md, "Lost
// samples").
inline constexpr int kMaxBridgedGap = 4;

template <class Arith, int N>
struct Config {
  using S = typename Arith::Signal;
  using C = typename Arith::Coef;
  using A = typename Arith::Angle;
  using W = typename Arith::Weight;

  C inv_sample_time{};
  C lag_phi[N] = {}, obs_p_gain[N] = {};
  W lag_input[N] = {};
  // Over a gap of d periods, index d - 2.
  C gap_inv_sample_time[kMaxBridgedGap - 1] = {};
  // The acceleration differentiates two velocity estimates, each the mean over its own
  // interval, so they lie (d_prev + d) / 2 periods apart: 2 / ((d_prev + d) T), index
  // d_prev + d - 2 (index 0: 1/T).
  C accel_inv_time[2 * kMaxBridgedGap - 1] = {};
  C gap_lag_phi[kMaxBridgedGap - 1][N] = {}, gap_obs_p_gain[kMaxBridgedGap - 1][N] = {};
  W gap_lag_input[kMaxBridgedGap - 1][N] = {};

  SosDesign velocity_filter{}, acceleration_filter{};
  // Each design's unchecked form (sos_unchecked_sums), set by quantize(); in a Config made
  // otherwise its `fit` is false, the safe value: the filters then check every addition.
  SosUncheckedSums velocity_sums{}, acceleration_sums{};
  bool use_module_velocity = false, use_module_acceleration = false;
  bool has_torque_sensors = false;
  bool model_based_uses_sensor = false;  // tau_L of eq. 3.16 from the torque sensors
  FrictionConfig<Arith> motor_friction[N] = {}, link_friction[N] = {};
  C rotor_inertia[N] = {};  // kg m^2, I_r of Parameters (the sensor side's M - I_r)
  bool has_rotor_inertia = false;  // some I_r,j != 0: without, the sensor side is the motor side's M
  bool has_payload = false;
  C payload[kPayloadParameters] = {};  // the payload's XX..M about the last link's origin (kg m^2, kg m, kg)

  bool enabled[kNumFamilies][N] = {};
  std::uint8_t enabled_families = 0;  // family bits enabled on at least one joint
  std::uint8_t joint_families[N] = {};  // family bits enabled on joint j
  C contact_ratio[kNumFamilies] = {};
  bool contact_on[kNumFamilies] = {};
  S constant_beta[N] = {}, constant_sensor_beta[N] = {};
  S model_band_constant[N] = {};

  C inv_bin_width{};
  int velocity_bins = 1;
  C velocity_gamma[N] = {}, velocity_sensor_gamma[N] = {};
  VelocityTableConfig<Arith> velocity_table[N] = {}, velocity_sensor_table[N] = {};

  S tv_alpha[N] = {};
  C tv_gamma[N] = {}, tv_eps_fr[N] = {};
  bool tv_lwr_variant[N] = {};
  C tv_lwr_c[N] = {};

  Combination combination = Combination::kAny;
  Family named_family = Family::kTimeVariant;
  int k_of_n = 1;

  int stale_cycles = 2;
  A position_min[N] = {}, position_max[N] = {};
  S motor_torque_max[N] = {}, sensor_torque_max[N] = {};
  S velocity_max[N] = {}, acceleration_max[N] = {};
};

template <class Arith>
constexpr FrictionConfig<Arith> quantize_friction(const FrictionParameters& p, double t) {
  FrictionConfig<Arith> f;
  f.kind = p.kind;
  f.coulomb_plus = Arith::signal(p.coulomb_plus);
  f.coulomb_minus = Arith::signal(p.coulomb_minus);
  f.deadband = Arith::signal(p.deadband);
  fx::Status ignore{};  // saturates only for a deadband of -2048 rad/s (then every qd above is C+)
  f.minus_deadband = Arith::neg(f.deadband, ignore);
  f.viscous = Arith::coef(p.viscous);
  if (p.kind == FrictionKind::kLuGre && p.sigma0 > 0) {
    f.t_sigma0 = Arith::coef(t * p.sigma0);
    f.damping = Arith::coef(p.sigma1 / (p.sigma0 * t));
    f.sigma2 = Arith::coef(p.sigma2);
    // The table spans alpha |qd| in [0, 10] (beyond, e^-10 = 4.5e-5 of Fs - Fc is left): the
    // same resolution in the Stribeck curve whatever alpha is, so the interpolation error
    // of s is at most (Fs - Fc) (10/32)^2 / 8 = 0.012 (Fs - Fc). Without a Stribeck term
    // (alpha = 0) s is constant and one step of 1 rad/s does.
    const double span = p.alpha > 0 ? 10.0 / p.alpha : static_cast<double>(kLugreTableSize - 1);
    const double step = span / (kLugreTableSize - 1);
    f.inv_table_step = Arith::coef(1.0 / step);
    for (int i = 0; i < kLugreTableSize; ++i) {
      const double v = i * step;
      const double s = p.fc + (p.fs - p.fc) * config_detail::cexp(-p.alpha * v);
      f.a_table[i] = Arith::signal(s > 0 ? t * p.sigma0 / s : 0.0);
    }
  }
  if (p.kind == FrictionKind::kSigmoid && p.phi2 > 0) f.sigmoid = quantize_sigmoid<Arith>(p.phi1, p.phi2, p.phi3);
  return f;
}

template <class Arith>
constexpr VelocityTableConfig<Arith> quantize_table(const VelocityTable& v) {
  VelocityTableConfig<Arith> c;
  for (int b = 0; b < kMaxVelocityBins; ++b) {
    c.model_error[b] = Arith::signal(v.model_error[b]);
    c.lower[b] = Arith::signal(v.lower[b]);
    c.upper[b] = Arith::signal(v.upper[b]);
  }
  return c;
}

template <class Arith, int N>
constexpr Config<Arith, N> quantize(const Parameters<N>& p) {
  Config<Arith, N> c;
  const double t = p.sample_time;
  c.inv_sample_time = Arith::coef(1.0 / t);
  for (int j = 0; j < N; ++j) {
    const double phi = config_detail::cexp(-p.observer_gain[j] * t);
    c.lag_phi[j] = Arith::coef(phi);
    c.lag_input[j] = Arith::weight((1.0 - phi) / 2.0);
    c.obs_p_gain[j] = Arith::coef((1.0 - phi) / t);
    double phi_d = phi;
    for (int d = 2; d <= kMaxBridgedGap; ++d) {
      phi_d *= phi;
      c.gap_lag_phi[d - 2][j] = Arith::coef(phi_d);
      c.gap_lag_input[d - 2][j] = Arith::weight((1.0 - phi_d) / 2.0);
      c.gap_obs_p_gain[d - 2][j] = Arith::coef((1.0 - phi_d) / (d * t));
    }
  }
  for (int d = 2; d <= kMaxBridgedGap; ++d) c.gap_inv_sample_time[d - 2] = Arith::coef(1.0 / (d * t));
  for (int i = 0; i < 2 * kMaxBridgedGap - 1; ++i) c.accel_inv_time[i] = Arith::coef(2.0 / ((i + 2) * t));
  c.velocity_filter = p.velocity_filter;
  c.acceleration_filter = p.acceleration_filter;
  c.velocity_sums = sos_unchecked_sums(p.velocity_filter);
  c.acceleration_sums = sos_unchecked_sums(p.acceleration_filter);
  c.use_module_velocity = p.use_module_velocity;
  c.use_module_acceleration = p.use_module_acceleration;
  c.has_torque_sensors = p.has_torque_sensors;
  c.has_payload = p.payload.mass > 0;
  if (c.has_payload) {
    double pi[kPayloadParameters] = {};
    payload_parameters(p.payload, pi);
    for (int k = 0; k < kPayloadParameters; ++k) c.payload[k] = Arith::coef(pi[k]);
  }
  c.model_based_uses_sensor = p.model_based_uses_sensor && p.has_torque_sensors;
  for (int f = 0; f < kNumFamilies; ++f) {
    c.contact_ratio[f] = Arith::coef(p.contact_ratio[f]);
    c.contact_on[f] = p.contact_ratio[f] > 0;
    for (int j = 0; j < N; ++j) {
      c.enabled[f][j] = p.enabled[f][j];
      if (p.enabled[f][j]) {
        c.enabled_families = static_cast<std::uint8_t>(c.enabled_families | (1u << f));
        c.joint_families[j] = static_cast<std::uint8_t>(c.joint_families[j] | (1u << f));
      }
    }
  }
  c.inv_bin_width = Arith::coef(1.0 / p.velocity_bin_width);
  c.velocity_bins = p.velocity_bins;
  for (int j = 0; j < N; ++j) {
    c.motor_friction[j] = quantize_friction<Arith>(p.motor_friction[j], t);
    c.link_friction[j] = quantize_friction<Arith>(p.link_friction[j], t);
    c.rotor_inertia[j] = Arith::coef(p.rotor_inertia[j]);
    c.has_rotor_inertia = c.has_rotor_inertia || p.rotor_inertia[j] != 0;
    c.position_min[j] = Arith::angle(p.position_min[j]);
    c.position_max[j] = Arith::angle(p.position_max[j]);
    c.motor_torque_max[j] = Arith::signal(p.motor_torque_max[j]);
    c.sensor_torque_max[j] = Arith::signal(p.sensor_torque_max[j]);
    c.velocity_max[j] = Arith::signal(p.velocity_max[j]);
    c.acceleration_max[j] = Arith::signal(p.acceleration_max[j]);
  }
  // Every family's parameters, each in the format its description names (families/).
  for_each_family([&]<class F>() {
    const auto from = F::parameters(p);
    const auto to = F::configured(c);
    for_each_parameter_index<F>([&](auto index) {
      constexpr std::size_t i = decltype(index)::value;
      constexpr ParamKind kind = F::kParams[i].kind;
      const auto& src = std::get<i>(from);
      auto& dst = std::get<i>(to);
      for (int j = 0; j < N; ++j) {
        if constexpr (kind == ParamKind::kSignal) {
          dst[j] = Arith::signal(src[j]);
        } else if constexpr (kind == ParamKind::kCoef) {
          dst[j] = Arith::coef(src[j]);
        } else if constexpr (kind == ParamKind::kChoice) {
          dst[j] = src[j];
        } else {
          dst[j] = quantize_table<Arith>(src[j]);
        }
      }
    });
  });
  c.combination = p.combination;
  c.named_family = p.named_family;
  c.k_of_n = p.k_of_n;
  c.stale_cycles = p.stale_cycles;
  return c;
}

}  // namespace tauguard::detector
