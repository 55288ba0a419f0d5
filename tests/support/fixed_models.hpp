// Test and figure support for the generated fixed-point models: one table per robot that
// pairs every fixed function with its double twin, its output formats and its proven
// bounds, and the checks that run states through them.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "tauguard/firmware/fixed/q_format.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::test {

struct State {
  std::vector<double> q, qd, qdd;
};
inline State zero_state(int n) {
  return {std::vector<double>(static_cast<std::size_t>(n)), std::vector<double>(static_cast<std::size_t>(n)),
          std::vector<double>(static_cast<std::size_t>(n))};
}

struct FixedEntry {
  std::string name;
  std::size_t outputs;
  // Evaluate at a state: double outputs; fixed outputs as values, and the flag.
  std::function<void(const State&, std::vector<double>&)> dbl;
  std::function<void(const State&, std::vector<double>&, bool&)> fx;
  const double* bound;
};

struct FixedResult {
  std::string name;
  double worst_error = 0;     // largest |fixed - double| over outputs and states
  double bound_at_worst = 0;  // the proven bound of the output where worst_ratio was reached
  double worst_ratio = 0;     // max (|fixed - double| - slack) / bound
  double max_bound = 0;
  bool saturated = false;
  // Smallest output seen, fixed and double (a threshold such as B_c must never be negative).
  double min_fixed = std::numeric_limits<double>::infinity();
  double min_double = std::numeric_limits<double>::infinity();
};

inline const std::vector<std::string> kObserverFunctions = {"momentum",      "coriolis_transpose_qd", "gravity",
                                                            "observer_terms", "mass_matrix",          "inverse_dynamics"};
inline const std::vector<std::string> kRegressorFunctions = {"base_regressor", "coriolis_transpose_regressor",
                                                             "regressor_pieces", "payload_observer_regressor",
                                                             "payload_regressor"};
// The model-based threshold of eq. 3.36 (robots with a model band file).
inline const std::vector<std::string> kBandFunctions = {"model_band"};

// The double reference is itself rounded (about 1e-15 relative); this slack keeps its
// rounding from being charged to the fixed-point code.
inline double reference_slack(double v) { return 1e-12 * (1.0 + std::abs(v)); }

template <class Api>
void accumulate(const State& x, const std::vector<std::string>& names, std::vector<FixedResult>& results) {
  static const std::vector<FixedEntry> table = Api::table();
  std::vector<double> d, f;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const FixedEntry* e = nullptr;
    for (const auto& t : table) {
      if (t.name == names[k]) e = &t;
    }
    if (!e) throw std::invalid_argument("no fixed function " + names[k]);
    FixedResult& r = results[k];
    r.name = names[k];
    bool sat = false;
    e->dbl(x, d);
    e->fx(x, f, sat);
    r.saturated = r.saturated || sat;
    for (std::size_t o = 0; o < e->outputs; ++o) {
      r.min_fixed = std::min(r.min_fixed, f[o]);
      r.min_double = std::min(r.min_double, d[o]);
      const double err = std::abs(f[o] - d[o]);
      const double b = e->bound[o];
      r.max_bound = std::max(r.max_bound, b);
      r.worst_error = std::max(r.worst_error, err);
      const double excess = std::max(0.0, err - reference_slack(d[o]));
      const double ratio = b > 0 ? excess / b : (excess > 0 ? std::numeric_limits<double>::infinity() : 0.0);
      if (ratio > r.worst_ratio) {
        r.worst_ratio = ratio;
        r.bound_at_worst = b;
      }
    }
  }
}

template <class Api>
std::vector<FixedResult> check_fixed(const robot::RobotDescription& robot, int states, unsigned seed,
                                     const std::vector<std::string>& names) {
  std::vector<FixedResult> results(names.size());
  std::mt19937_64 rng(seed);
  const int n = robot.dof();
  State x = zero_state(n);
  for (int s = 0; s < states; ++s) {
    for (int i = 0; i < n; ++i) {
      const auto& l = robot.joints[static_cast<std::size_t>(i)].limits;
      x.q[static_cast<std::size_t>(i)] = std::uniform_real_distribution<double>(l.position_min, l.position_max)(rng);
      x.qd[static_cast<std::size_t>(i)] = std::uniform_real_distribution<double>(-l.velocity, l.velocity)(rng);
      x.qdd[static_cast<std::size_t>(i)] = std::uniform_real_distribution<double>(-l.acceleration, l.acceleration)(rng);
    }
    accumulate<Api>(x, names, results);
  }
  return results;
}

// Range corners: positions all at the lower limit, all at the upper, and alternating;
// velocities at +-limit in every sign pattern; accelerations at the limit with the
// velocity's sign and against it.
template <class Api>
std::vector<FixedResult> check_fixed_corners(const robot::RobotDescription& robot) {
  std::vector<std::string> names = kObserverFunctions;
  names.insert(names.end(), kRegressorFunctions.begin(), kRegressorFunctions.end());
  if constexpr (Api::kHasModelBand) names.insert(names.end(), kBandFunctions.begin(), kBandFunctions.end());
  std::vector<FixedResult> results(names.size());
  const int n = robot.dof();
  State x = zero_state(n);
  for (int pos = 0; pos < 3; ++pos) {
    for (unsigned signs = 0; signs < (1u << n); ++signs) {
      for (int along = 0; along < 2; ++along) {
        for (int i = 0; i < n; ++i) {
          const auto& l = robot.joints[static_cast<std::size_t>(i)].limits;
          const bool hi = pos == 1 || (pos == 2 && i % 2 == 1);
          const double sgn = (signs >> i) & 1u ? 1.0 : -1.0;
          x.q[static_cast<std::size_t>(i)] = hi ? l.position_max : l.position_min;
          x.qd[static_cast<std::size_t>(i)] = sgn * l.velocity;
          x.qdd[static_cast<std::size_t>(i)] = (along ? sgn : -sgn) * l.acceleration;
        }
        accumulate<Api>(x, names, results);
      }
    }
  }
  return results;
}

template <class Api>
bool inverse_dynamics_flags(const State& x) {
  std::vector<double> f;
  bool sat = false;
  for (const auto& e : Api::table()) {
    if (e.name == "inverse_dynamics") e.fx(x, f, sat);
  }
  return sat;
}

}  // namespace tauguard::test

// One robot's table: every fixed function next to its double twin. The struct's common part
// (the functions every generated model has); TAUGUARD_FIXED_API adds the model-based band
// (robots with a model band file), TAUGUARD_FIXED_API_WITHOUT_BAND leaves it out.
#define TAUGUARD_FIXED_API_COMMON(NS)                                                                               \
    static constexpr const char* name = #NS;                                                                        \
    static constexpr int n = generated::NS::kDof;                                                                   \
    static constexpr int nb = generated::NS::kNumBaseParameters;                                                    \
    struct In {                                                                                                     \
      double q[n], qd[n], qdd[n];                                                                                   \
      std::int32_t rq[n], rqd[n], rqdd[n];                                                                          \
      explicit In(const State& x) {                                                                                 \
        for (int i = 0; i < n; ++i) {                                                                               \
          q[i] = x.q[static_cast<std::size_t>(i)];                                                                  \
          qd[i] = x.qd[static_cast<std::size_t>(i)];                                                                \
          qdd[i] = x.qdd[static_cast<std::size_t>(i)];                                                              \
          rq[i] = static_cast<std::int32_t>(std::llround(std::ldexp(q[i], generated::NS::kAngleFrac)));             \
          rqd[i] = static_cast<std::int32_t>(std::llround(std::ldexp(qd[i], generated::NS::kQdFrac[i])));           \
          rqdd[i] = static_cast<std::int32_t>(std::llround(std::ldexp(qdd[i], generated::NS::kQddFrac[i])));        \
        }                                                                                                           \
      }                                                                                                             \
    };                                                                                                              \
    template <std::size_t N>                                                                                        \
    static void values(const std::int32_t (&raw)[N], const std::int8_t (&frac)[N], std::vector<double>& out) {      \
      out.resize(N);                                                                                                \
      for (std::size_t k = 0; k < N; ++k) out[k] = std::ldexp(static_cast<double>(raw[k]), -frac[k]);               \
    }                                                                                                               \
    template <std::size_t N>                                                                                        \
    static void copy(const double (&v)[N], std::vector<double>& out) {                                              \
      out.assign(v, v + N);                                                                                         \
    }                                                                                                               \
    /* One entry: the double function and its fixed twin on the same state. */              \
    template <std::size_t N, class D, class X>                                                                      \
    static FixedEntry entry(const char* fname, D dbl, X fix, const std::int8_t (&frac)[N], const double* bound) {   \
      return {fname, N,                                                                                             \
              [dbl](const State& x, std::vector<double>& o) {                                                       \
                In in(x);                                                                                           \
                double v[N];                                                                                        \
                dbl(in, v);                                                                                         \
                copy(v, o);                                                                                         \
              },                                                                                                    \
              [fix, &frac](const State& x, std::vector<double>& o, bool& sat) {                                     \
                In in(x);                                                                                           \
                std::int32_t r[N];                                                                                  \
                fx::Status st;                                                                                      \
                fix(in, r, st);                                                                                     \
                values(r, frac, o);                                                                                 \
                sat = sat || st.saturated;                                                                          \
              },                                                                                                    \
              bound};                                                                                               \
    }                                                                                                               \
    static std::vector<FixedEntry> common_table() {                                                                        \
      namespace G = generated::NS;                                                                                  \
      namespace B = generated::NS::fx_bounds;                                                                       \
      constexpr int e = G::kNumPieceEntries;                                                                        \
      using S = fx::Status;                                                                                         \
      return {                                                                                                      \
          entry<n>("momentum", [](const In& i, double(&v)[n]) { G::momentum(i.q, i.qd, v); },                       \
                   [](const In& i, std::int32_t(&r)[n], S& s) { G::momentum_fx(i.rq, i.rqd, r, s); },               \
                   G::k_momentum_frac, B::k_momentum_bound),                                                        \
          entry<n>("coriolis_transpose_qd", [](const In& i, double(&v)[n]) { G::coriolis_transpose_qd(i.q, i.qd, v); }, \
                   [](const In& i, std::int32_t(&r)[n], S& s) { G::coriolis_transpose_qd_fx(i.rq, i.rqd, r, s); },  \
                   G::k_coriolis_transpose_qd_frac, B::k_coriolis_transpose_qd_bound),                              \
          entry<n>("gravity", [](const In& i, double(&v)[n]) { G::gravity(i.q, v); },                               \
                   [](const In& i, std::int32_t(&r)[n], S& s) { G::gravity_fx(i.rq, r, s); }, G::k_gravity_frac,    \
                   B::k_gravity_bound),                                                                             \
          entry<3 * n>("observer_terms", [](const In& i, double(&v)[3 * n]) { G::observer_terms(i.q, i.qd, v); },   \
                       [](const In& i, std::int32_t(&r)[3 * n], S& s) { G::observer_terms_fx(i.rq, i.rqd, r, s); }, \
                       G::k_observer_terms_frac, B::k_observer_terms_bound),                                        \
          entry<n * n>("mass_matrix", [](const In& i, double(&v)[n * n]) { G::mass_matrix(i.q, v); },               \
                       [](const In& i, std::int32_t(&r)[n * n], S& s) { G::mass_matrix_fx(i.rq, r, s); },           \
                       G::k_mass_matrix_frac, B::k_mass_matrix_bound),                                              \
          entry<n>("inverse_dynamics", [](const In& i, double(&v)[n]) { G::inverse_dynamics(i.q, i.qd, i.qdd, v); }, \
                   [](const In& i, std::int32_t(&r)[n], S& s) { G::inverse_dynamics_fx(i.rq, i.rqd, i.rqdd, r, s); }, \
                   G::k_inverse_dynamics_frac, B::k_inverse_dynamics_bound),                                        \
          entry<n * nb>("base_regressor",                                                                           \
                        [](const In& i, double(&v)[n * nb]) { G::base_regressor(i.q, i.qd, i.qdd, v); },            \
                        [](const In& i, std::int32_t(&r)[n * nb], S& s) {                                           \
                          G::base_regressor_fx(i.rq, i.rqd, i.rqdd, r, s);                                          \
                        },                                                                                          \
                        G::k_base_regressor_frac, B::k_base_regressor_bound),                                       \
          entry<n * nb>("coriolis_transpose_regressor",                                                             \
                        [](const In& i, double(&v)[n * nb]) { G::coriolis_transpose_regressor(i.q, i.qd, v); },     \
                        [](const In& i, std::int32_t(&r)[n * nb], S& s) {                                           \
                          G::coriolis_transpose_regressor_fx(i.rq, i.rqd, r, s);                                    \
                        },                                                                                          \
                        G::k_coriolis_transpose_regressor_frac, B::k_coriolis_transpose_regressor_bound),           \
          entry<e>("regressor_pieces", [](const In& i, double(&v)[e]) { G::regressor_pieces(i.q, v); },             \
                   [](const In& i, std::int32_t(&r)[e], S& s) { G::regressor_pieces_fx(i.rq, r, s); },              \
                   G::k_regressor_pieces_frac, B::k_regressor_pieces_bound),                                        \
          entry<30 * n>("payload_observer_regressor",                                                               \
                        [](const In& i, double(&v)[30 * n]) { G::payload_observer_regressor(i.q, i.qd, v); },       \
                        [](const In& i, std::int32_t(&r)[30 * n], S& s) {                                           \
                          G::payload_observer_regressor_fx(i.rq, i.rqd, r, s);                                      \
                        },                                                                                          \
                        G::k_payload_observer_regressor_frac, B::k_payload_observer_regressor_bound),               \
          entry<10 * n>("payload_regressor",                                                                        \
                        [](const In& i, double(&v)[10 * n]) { G::payload_regressor(i.q, i.qd, i.qdd, v); },         \
                        [](const In& i, std::int32_t(&r)[10 * n], S& s) {                                           \
                          G::payload_regressor_fx(i.rq, i.rqd, i.rqdd, r, s);                                       \
                        },                                                                                          \
                        G::k_payload_regressor_frac, B::k_payload_regressor_bound),                                 \
      };                                                                                                            \
    }                                                                                                               \

#define TAUGUARD_FIXED_API(NS)                                                                                      \
  namespace tauguard::test {                                                                                        \
  struct NS##_fx_api {                                                                                              \
    TAUGUARD_FIXED_API_COMMON(NS)                                                                                   \
    static constexpr bool kHasModelBand = true;                                                                     \
    /* The detector's one-pass function against the three it stands for, at one state: the */                      \
    /* outputs that differ (fixed: raw value or format; double: value), and the flags. */                           \
    static int one_pass_differences(const State& x, double& magnitude) {                                            \
      namespace G = generated::NS;                                                                                  \
      const In in(x);                                                                                               \
      fx::Status s_all, s_parts;                                                                                    \
      std::int32_t all[5 * n], obs[3 * n], tau[n], band[n];                                                         \
      G::observer_and_model_terms_fx(in.rq, in.rqd, in.rqdd, all, s_all);                                           \
      G::observer_terms_fx(in.rq, in.rqd, obs, s_parts);                                                            \
      G::inverse_dynamics_fx(in.rq, in.rqd, in.rqdd, tau, s_parts);                                                 \
      G::model_band_fx(in.rq, in.rqd, in.rqdd, band, s_parts);                                                      \
      double dall[5 * n], dobs[3 * n], dtau[n], dband[n];                                                           \
      G::observer_and_model_terms(in.q, in.qd, in.qdd, dall);                                                       \
      G::observer_terms(in.q, in.qd, dobs);                                                                         \
      G::inverse_dynamics(in.q, in.qd, in.qdd, dtau);                                                               \
      G::model_band(in.q, in.qd, in.qdd, dband);                                                                    \
      const auto& f_all = G::k_observer_and_model_terms_frac;                                                       \
      int d = s_all.saturated != s_parts.saturated;                                                                 \
      for (int k = 0; k < 5 * n; ++k) {                                                                             \
        const int part = k < 3 * n ? 0 : (k < 4 * n ? 1 : 2);                                                       \
        const int i = part == 0 ? k : k - (part + 2) * n;                                                           \
        const std::int32_t raw = part == 0 ? obs[i] : (part == 1 ? tau[i] : band[i]);                               \
        const int frac = part == 0 ? G::k_observer_terms_frac[i]                                                    \
                                   : (part == 1 ? G::k_inverse_dynamics_frac[i] : G::k_model_band_frac[i]);         \
        const double v = part == 0 ? dobs[i] : (part == 1 ? dtau[i] : dband[i]);                                    \
        d += all[k] != raw || f_all[k] != frac || dall[k] != v;                                                     \
        magnitude += std::abs(static_cast<double>(all[k]));                                                         \
      }                                                                                                             \
      return d;                                                                                                     \
    }                                                                                                               \
    static std::vector<FixedEntry> table() {                                                                        \
      namespace G = generated::NS;                                                                                  \
      namespace B = generated::NS::fx_bounds;                                                                       \
      using S = fx::Status;                                                                                         \
      std::vector<FixedEntry> t = common_table();                                                                   \
      t.push_back(entry<n>("model_band", [](const In& i, double(&v)[n]) { G::model_band(i.q, i.qd, i.qdd, v); },    \
                   [](const In& i, std::int32_t(&r)[n], S& s) { G::model_band_fx(i.rq, i.rqd, i.rqdd, r, s); },     \
                   G::k_model_band_frac, B::k_model_band_bound));                                                   \
      return t;                                                                                                     \
    }                                                                                                               \
  };                                                                                                                \
  }

#define TAUGUARD_FIXED_API_WITHOUT_BAND(NS)                                                                         \
  namespace tauguard::test {                                                                                        \
  struct NS##_fx_api {                                                                                              \
    TAUGUARD_FIXED_API_COMMON(NS)                                                                                   \
    static constexpr bool kHasModelBand = false;                                                                    \
    static std::vector<FixedEntry> table() { return common_table(); }                                               \
  };                                                                                                                \
  }
