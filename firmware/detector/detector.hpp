// The collision detector: one step() per control cycle, a pure function of the state held
// here and the cycle's Input. Statically sized for the robot it is bound to; no heap,
// exceptions, RTTI, recursion, stdio, and (with FixedArith) no floating point.
//
//   Monitor -> StateEstimate -> Friction -> Observers -> Thresholds -> Decision
//
// Arith is FixedArith (the MCU build) or DoubleArith (its twin on the host); Model is the
// robot's binding (model_binding.hpp); Probe marks the end of each stage for measurements
// (stage_probe.hpp; the default does nothing). Config is referenced, not copied: on the MCU
// it is an inline constexpr object in flash. docs/detector.md derives every formula used here.
#pragma once

#include <cstdint>

#include "detector/arith.hpp"
#include "detector/config.hpp"
#include "detector/families.hpp"
#include "detector/families/all.hpp"
#include "detector/friction.hpp"
#include "detector/io.hpp"
#include "detector/lag.hpp"
#include "detector/sos_filter.hpp"
#include "detector/stage_probe.hpp"

namespace tauguard::detector {

// The residual each family watches, indexed by Family.
inline constexpr auto kFamilyResiduals = [] {
  struct Table {
    Residual r[kNumFamilies]{};
    constexpr Residual operator[](int f) const { return r[f]; }
  } t;
  for_each_family([&]<class F>() { t.r[static_cast<int>(F::kId)] = F::kResidual; });
  return t;
}();

template <class Arith, class Model, class Probe = NoStageProbe>
class Detector {
 public:
  static constexpr int N = Model::kDof;
  using A = Arith;
  using S = typename Arith::Signal;
  using C = typename Arith::Coef;
  using InputT = Input<Arith, N>;
  using OutputT = Output<Arith, N>;
  using ConfigT = Config<Arith, N>;

  explicit constexpr Detector(const ConfigT& config) : cfg_(config) {}

  const ConfigT& config() const { return cfg_; }
  const OutputT& output() const { return out_; }

  // What a family's band() reads of the cycle (families/family.hpp): h (eq. 5.30), the lags
  // of the friction estimate, of sgn(qd) and of the velocity tables' model errors, the
  // velocity bin, the model-based band (generated part plus constant).
  constexpr S h(int j) const { return out_.h[j]; }
  constexpr S friction_lag(int j) const { return friction_lag_[j].y; }
  constexpr S sign_lag(int j) const { return sign_lag_[j].y; }
  constexpr S fme_lag(int j) const { return fme_lag_[j].y; }
  constexpr S sfe_lag(int j) const { return sfe_lag_[j].y; }
  constexpr int bin(int j) const { return bin_[j]; }
  constexpr S model_band(int j) const { return model_band_[j]; }

  const OutputT& step(const InputT& in) {
    Probe::begin();
    fx::Status st{};
    std::uint32_t faults = 0;
    ++out_.cycle;

    if (in.reset) reset_latches();
    out_.hal_fault = in.hal_fault;
    if (in.hal_fault != 0) faults |= kFaultHalCheck;

    // Monitor: freshness and sequence. A repeated sample is not processed (the observers
    // must not integrate one sample twice); more than stale_cycles repeats is a fault. A
    // jump is a fault too; when it is short (samples lost on the bus), the estimates step
    // over the whole gap, so that they are right again once the fault is reset.
    bool fresh = true;
    int gap = 1;  // periods since the last fresh sample
    if (primed_) {
      if (in.sequence == last_sequence_) {
        fresh = false;
        if (++stale_count_ > cfg_.stale_cycles) faults |= kFaultStaleInput;
      } else {
        const std::uint32_t d = in.sequence - last_sequence_;
        if (d != 1u) {
          faults |= kFaultSequenceJump;
          if (d <= static_cast<std::uint32_t>(kMaxBridgedGap)) gap = static_cast<int>(d);
        }
        stale_count_ = 0;
      }
    }
    last_sequence_ = in.sequence;
    faults |= check_raw(in);
    Probe::end(Stage::kMonitor);

    if (fresh) {
      estimate_state(in, gap, st);
      faults |= check_estimate();
      Probe::end(Stage::kStateEstimate);
      run_observers(in, gap, st);
      Probe::end(Stage::kObservers);
      evaluate_families(st);
      primed_ = true;
    }
    if (st.saturated) faults |= kFaultSaturation;
    decide(faults);
    Probe::end(Stage::kDecision);
    return out_;
  }

 private:
  std::uint32_t check_raw(const InputT& in) const {
    std::uint32_t f = 0;
    fx::Status ignore{};
    for (int j = 0; j < N; ++j) {
      if (A::angle_less(in.q[j], cfg_.position_min[j]) || A::angle_less(cfg_.position_max[j], in.q[j])) {
        f |= kFaultRawOutOfRange;
      }
      if (A::less(cfg_.motor_torque_max[j], A::abs(in.tau_m[j], ignore))) f |= kFaultRawOutOfRange;
      if (cfg_.has_torque_sensors && A::less(cfg_.sensor_torque_max[j], A::abs(in.tau_s[j], ignore))) {
        f |= kFaultRawOutOfRange;
      }
    }
    return f;
  }

  std::uint32_t check_estimate() const {
    std::uint32_t f = 0;
    fx::Status ignore{};
    for (int j = 0; j < N; ++j) {
      if (A::less(cfg_.velocity_max[j], A::abs(out_.qd[j], ignore))) f |= kFaultImplausibleVelocity;
      if (A::less(cfg_.acceleration_max[j], A::abs(out_.qdd[j], ignore))) f |= kFaultImplausibleAcceleration;
    }
    return f;
  }

  // Velocity: differentiated angles through the velocity filter, or the module's value.
  // Acceleration: the filtered velocity differentiated, through the acceleration filter, or
  // the module's value. On the first sample the filters start at rest. Over a gap of
  // `gap` periods the differences are divided by the time they span (the filters step once).
  void estimate_state(const InputT& in, int gap, fx::Status& st) {
    const C inv_t = gap == 1 ? cfg_.inv_sample_time : cfg_.gap_inv_sample_time[gap - 2];
    const C inv_t_acc = cfg_.accel_inv_time[last_gap_ + gap - 2];
    last_gap_ = gap;
    // The filters' unchecked sums (sos_filter_design.hpp) come from the Config, which
    // carries each design's form (quantize() makes it, as it makes enabled_families), so
    // nothing is cached here: the replay image fills its Config after the detector is built.
    for (int j = 0; j < N; ++j) {
      S qd{};
      if (cfg_.use_module_velocity) {
        qd = in.qd[j];
      } else {
        const S raw = primed_ ? A::angle_difference_scaled(in.q[j], q_prev_[j], inv_t, st) : A::zero();
        qd = velocity_filter_[j].step(cfg_.velocity_filter, cfg_.velocity_sums, raw, st);
      }
      S qdd{};
      if (cfg_.use_module_acceleration) {
        qdd = in.qdd[j];
      } else {
        const S raw = primed_ ? A::scale(A::sub(qd, out_.qd[j], st), inv_t_acc, st) : A::zero();
        qdd = acceleration_filter_[j].step(cfg_.acceleration_filter, cfg_.acceleration_sums, raw, st);
      }
      q_prev_[j] = in.q[j];
      out_.qd[j] = qd;
      out_.qdd[j] = qdd;
    }
  }

  // Friction, model terms, the observers r (4.4), r_s (4.9), h (5.30, = h-hat of 4.26) and
  // the direct estimate tau_c (3.16), and the lags the thresholds need. Over a gap the lags
  // step over its whole length (exact for inputs linear over it); friction steps once.
  void run_observers(const InputT& in, int gap, fx::Status& st) {
    S p[N], ctqd[N], g[N], tau[N], band[N];
    // With the model-based family, one generated pass gives the observer's terms and the
    // family's (sharing their sines, rotations and products); without it, the observer's.
    const bool model_based = (cfg_.enabled_families & family_bit(Family::kModelBased)) != 0;
    if (model_based) {
      Model::observer_and_model_terms(in.q, out_.qd, out_.qdd, p, ctqd, g, tau, band, st);
    } else {
      Model::observer_terms(in.q, out_.qd, p, ctqd, g, st);
    }
    if (cfg_.has_payload) add_payload(in, model_based, p, ctqd, g, tau, st);
    // On the first fresh sample the observers and lags start (at zero, keeping this
    // sample's inputs); from the next one on they step. One test per joint, not one per
    // lag: the start is the detector's, the same for all of them.
    const bool start = !primed_;
    const bool bridged = gap != 1;
    for (int j = 0; j < N; ++j) {
      out_.tau_fr[j] = friction_step(cfg_.motor_friction[j], motor_friction_[j], out_.qd[j], st);
      const S model = A::sub(ctqd[j], g[j], st);  // C' qd - g
      const S u = A::sub(A::add(in.tau_m[j], model, st), out_.tau_fr[j], st);
      S us = A::zero(), p_link = A::zero();
      if (cfg_.has_torque_sensors) {
        out_.tau_fr_link[j] = friction_step(cfg_.link_friction[j], link_friction_[j], out_.qd[j], st);
        us = A::sub(A::add(in.tau_s[j], model, st), out_.tau_fr_link[j], st);
        // The sensor measures behind the rotor: its observer's momentum is the link's alone,
        // (M - I_r) qd (C and g hold no rotor term). Without rotors (the LWR's model) it is p.
        p_link = cfg_.has_rotor_inertia ? A::sub(p[j], A::scale(out_.qd[j], cfg_.rotor_inertia[j], st), st) : p[j];
      }
      // The inputs of the lags of the thresholds' friction and table terms, which are
      // stepped every cycle whichever families are enabled: a lag's value is its whole
      // history, so every family's band edges in Output stay meaningful, and the cycle's
      // cost does not depend on them.
      const S sign = A::unit(A::sign(out_.qd[j]));
      const int bin = velocity_bin(out_.qd[j], st);
      const S fme = cfg_.velocity_table[j].model_error[bin];
      const S sfe = cfg_.velocity_sensor_table[j].model_error[bin];
      bin_[j] = bin;
      if (start) [[unlikely]] {
        momentum_difference_[j].start(p[j]);
        out_.r[j] = motor_observer_[j].start(u);
        out_.h[j] = model_observer_[j].start(model);
        if (cfg_.has_torque_sensors) {
          link_momentum_difference_[j].start(p_link);
          out_.r_s[j] = sensor_observer_[j].start(us);
        }
        friction_lag_[j].start(out_.tau_fr[j]);
        sign_lag_[j].start(sign);
        fme_lag_[j].start(fme);
        sfe_lag_[j].start(sfe);
        continue;
      }
      const typename Arith::Weight w = bridged ? cfg_.gap_lag_input[gap - 2][j] : cfg_.lag_input[j];
      const C kp = bridged ? cfg_.gap_obs_p_gain[gap - 2][j] : cfg_.obs_p_gain[j];
      const S dp = momentum_difference_[j].step(kp, p[j], st);  // the same for r and h
      out_.r[j] = motor_observer_[j].step(w, dp, u, st);
      out_.h[j] = model_observer_[j].step(w, dp, model, st);
      if (cfg_.has_torque_sensors) {
        const S dp_link = cfg_.has_rotor_inertia ? link_momentum_difference_[j].step(kp, p_link, st) : dp;
        out_.r_s[j] = sensor_observer_[j].step(w, dp_link, us, st);
      }
      friction_lag_[j].step(w, out_.tau_fr[j], st);
      sign_lag_[j].step(w, sign, st);
      fme_lag_[j].step(w, fme, st);
      sfe_lag_[j].step(w, sfe, st);
    }
    if (model_based) {
      // Eq. 3.16: tau_c = Y theta - tau_L + tau_fr, tau_L measured by the torque sensors
      // (then with the link-side friction) or taken as the motor torque.
      const bool sensor = cfg_.model_based_uses_sensor;
      for (int j = 0; j < N; ++j) {
        const S tau_l = sensor ? in.tau_s[j] : in.tau_m[j];
        const S fr = sensor ? out_.tau_fr_link[j] : out_.tau_fr[j];
        // Behind the rotor the sensor sees the link's dynamics alone: tau - I_r qdd.
        const S model_tau = sensor && cfg_.has_rotor_inertia
                                ? A::sub(tau[j], A::scale(out_.qdd[j], cfg_.rotor_inertia[j], st), st)
                                : tau[j];
        out_.tau_c[j] = A::add(A::sub(model_tau, tau_l, st), fr, st);
        model_band_[j] = A::add(band[j], cfg_.model_band_constant[j], st);
      }
    }
  }

  // The run's flange payload on top of the generated model: its [p; C' qd; g] (and tau with
  // the model-based family) are the last link's regressor columns times its parameters.
  void add_payload(const InputT& in, bool model_based, S (&p)[N], S (&ctqd)[N], S (&g)[N], S (&tau)[N], fx::Status& st) {
    constexpr int K = kPayloadParameters;
    const auto dot = [&](const S* y) {
      S sum = A::zero();
      for (int k = 0; k < K; ++k) sum = A::add(sum, A::scale(y[k], cfg_.payload[k], st), st);
      return sum;
    };
    S y[3 * N * K];
    Model::payload_observer_regressor(in.q, out_.qd, y, st);
    for (int j = 0; j < N; ++j) {
      p[j] = A::add(p[j], dot(&y[j * K]), st);
      ctqd[j] = A::add(ctqd[j], dot(&y[(N + j) * K]), st);
      g[j] = A::add(g[j], dot(&y[(2 * N + j) * K]), st);
    }
    if (model_based) {
      S yt[N * K];
      Model::payload_regressor(in.q, out_.qd, out_.qdd, yt, st);
      for (int j = 0; j < N; ++j) tau[j] = A::add(tau[j], dot(&yt[j * K]), st);
    }
  }

  // Nearest bin of the velocity tables, clamped to the table.
  int velocity_bin(S qd, fx::Status& st) const {
    const int half = cfg_.velocity_bins / 2;
    S x = A::scale(qd, cfg_.inv_bin_width, st);
    if constexpr (!A::kIsFixed) {
      // A double can be beyond int; a Q20 signal is below 2048 bins, so the fixed build
      // rounds it as it is (the index is clamped below either way: the same bin).
      const S limit = A::from_int(half + 1);
      if (A::less(limit, x)) x = limit;
      if (A::less(x, A::neg(limit, st))) x = A::neg(limit, st);
    }
    int b = A::round_index(x) + half;
    if (b < 0) b = 0;
    if (b > cfg_.velocity_bins - 1) b = cfg_.velocity_bins - 1;
    return b;
  }


  // Band edges of every family on every joint: each family's own equation
  // (families/<family>.hpp) on this cycle's state; one pass over the joints per probe
  // stage, for the families counted in it.
  void evaluate_families(fx::Status& st) {
    for_each_stage_group([&]<class... F>() TAUGUARD_INLINE {
      for (int j = 0; j < N; ++j) {
        (F::template band<A>(cfg_, *this, j, out_.lower[static_cast<int>(F::kId)][j], out_.upper[static_cast<int>(F::kId)][j],
                             st),
         ...);
      }
      // The families of one group share their stage (for_each_stage_group).
      constexpr Stage stages[] = {F::kStage...};
      Probe::end(stages[0]);
    });
    // Per joint, the crossed bits of all six families, then the families enabled on the
    // joint kept (a disabled family's bits are 0). Every band is computed every cycle, so
    // testing a disabled one is harmless, and one mask per joint costs less than a test
    // of the enabled flags per family: no branch per family.
    std::uint8_t contact[N] = {};
    for (int j = 0; j < N; ++j) {
      unsigned bits = 0;
      for_each_family([&]<class F>() TAUGUARD_INLINE {
        constexpr int f = static_cast<int>(F::kId);
        const S x = residual<F::kResidual>(j);
        const unsigned outside = static_cast<unsigned>(A::less(out_.upper[f][j], x)) |
                                 static_cast<unsigned>(A::less(x, out_.lower[f][j]));
        bits |= outside << f;
      });
      out_.crossed[j] = static_cast<std::uint8_t>(bits & cfg_.joint_families[j]);
    }
    // Contact levels, family by family, for the families that have one.
    for (int f = 0; f < kNumFamilies; ++f) {
      const std::uint8_t bit = family_bit(static_cast<Family>(f));
      if ((cfg_.enabled_families & bit) == 0 || !cfg_.contact_on[f]) continue;
      const S* residual = residuals_of(static_cast<Family>(f));
      const S* lower = out_.lower[f];
      const S* upper = out_.upper[f];
      const bool* enabled = cfg_.enabled[f];
      for (int j = 0; j < N; ++j) {
        if (!enabled[j]) continue;
        // Contact level: the band shrunk about its centre by contact_ratio.
        const S lo = lower[j], hi = upper[j], x = residual[j];
        const S mid = A::scale(A::add(lo, hi, st), A::coef_half(), st);
        const S half = A::scale(A::scale(A::sub(hi, lo, st), A::coef_half(), st), cfg_.contact_ratio[f], st);
        if (A::less(A::add(mid, half, st), x) || A::less(x, A::sub(mid, half, st))) {
          contact[j] = static_cast<std::uint8_t>(contact[j] | bit);
        }
      }
    }
    for (int j = 0; j < N; ++j) out_.contact[j] = contact[j];
    Probe::end(Stage::kCrossings);
  }

  // The residual R on joint j.
  template <Residual R>
  S residual(int j) const {
    if constexpr (R == Residual::kSensor) return out_.r_s[j];
    if constexpr (R == Residual::kDirect) return out_.tau_c[j];
    return out_.r[j];
  }

  // The residual a family watches, for every joint (the family's kResidual).
  const S* residuals_of(Family f) const {
    switch (kFamilyResiduals[static_cast<int>(f)]) {
      case Residual::kMotor:
        return out_.r;
      case Residual::kSensor:
        return out_.r_s;
      case Residual::kDirect:
        return out_.tau_c;
    }
    return out_.r;
  }

  void decide(std::uint32_t faults) {
    std::uint8_t crossing = 0;
    const std::uint8_t enabled = cfg_.enabled_families;
    out_.candidate_joint = -1;
    for (int j = 0; j < N; ++j) crossing = static_cast<std::uint8_t>(crossing | out_.crossed[j]);
    out_.families_crossing = crossing;

    std::uint8_t deciding = 0;  // the families whose verdict counts
    bool now = false;
    switch (cfg_.combination) {
      case Combination::kAny:
        deciding = enabled;
        now = crossing != 0;
        break;
      case Combination::kNamed:
        deciding = family_bit(cfg_.named_family);
        now = (crossing & deciding) != 0;
        break;
      case Combination::kKOfN: {
        deciding = enabled;
        int count = 0;
        for (int f = 0; f < kNumFamilies; ++f) count += (crossing >> f) & 1;
        now = count >= cfg_.k_of_n && cfg_.k_of_n > 0;
        break;
      }
    }
    // Candidate link: the most distal joint whose residual crossed a deciding band (a
    // contact on link i shows on joints 1..i only).
    for (int j = N - 1; j >= 0; --j) {
      if (out_.crossed[j] & deciding) {
        out_.candidate_joint = static_cast<std::int8_t>(j);
        break;
      }
    }
    out_.collision_now = now;
    if (now && !out_.collision) {
      out_.collision = true;
      if (!out_.detected) {
        out_.detected = true;
        out_.first_detection_cycle = out_.cycle;
        out_.first_candidate_joint = out_.candidate_joint;
      }
    }
    out_.faults = faults;
    out_.latched_faults |= faults;
    out_.safe_output = out_.collision || out_.latched_faults != 0;
  }

  // A reset clears the latches; a condition still present this cycle latches again in
  // decide(), so a reset can never hide an active fault or collision.
  void reset_latches() {
    out_.collision = false;
    out_.latched_faults = 0;
  }

  const ConfigT& cfg_;
  OutputT out_{};
  bool primed_ = false;
  std::uint32_t last_sequence_ = 0;
  int stale_count_ = 0;
  int last_gap_ = 1;  // periods the last velocity difference spanned
  typename Arith::Angle q_prev_[N] = {};
  SosFilter<Arith, 4> velocity_filter_[N] = {};
  SosFilter<Arith, 0> acceleration_filter_[N] = {};
  FrictionState<Arith> motor_friction_[N] = {}, link_friction_[N] = {};
  MomentumDifference<Arith> momentum_difference_[N] = {};       // of p = M qd (r and h)
  MomentumDifference<Arith> link_momentum_difference_[N] = {};  // of (M - I_r) qd (r_s)
  MomentumObserver<Arith> motor_observer_[N] = {}, sensor_observer_[N] = {}, model_observer_[N] = {};
  Lag<Arith> friction_lag_[N] = {}, sign_lag_[N] = {}, fme_lag_[N] = {}, sfe_lag_[N] = {};
  int bin_[N] = {};
  S model_band_[N] = {};
};

}  // namespace tauguard::detector
