// Host time per call of the generated double model functions of the LWR beside orocos
// KDL's ChainDynParam on the same inputs in the same run. A benchmark, not a test: run
//   build/release/tests/bench_model      (or toolchain/print-model-figures.sh)
#include <benchmark/benchmark.h>

#include <kdl/chaindynparam.hpp>
#include <random>

#include "lwr4/lwr4_model.hpp"
#include "lwr4/lwr4_model_fx.hpp"
#include <cmath>
#include "support/kdl_reference.hpp"
#include "support/robots.hpp"

namespace gen = tauguard::generated::lwr4;

namespace {

struct Inputs {
  double q[7], qd[7], qdd[7];
  KDL::JntArray kq{7}, kqd{7};
  Inputs() {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int i = 0; i < 7; ++i) {
      q[i] = u(rng);
      qd[i] = u(rng);
      kq(static_cast<unsigned>(i)) = q[i];
      kqd(static_cast<unsigned>(i)) = qd[i];
    }
    // Drawn after q and qd, so that their values (and the earlier figures) are unchanged.
    for (int i = 0; i < 7; ++i) qdd[i] = u(rng);
  }
};

KDL::ChainDynParam kdl_dynamics() {
  static const KDL::Chain chain = tauguard::test::to_kdl_chain(tauguard::test::shipped_robot("lwr4"));
  return KDL::ChainDynParam(chain, KDL::Vector(0, 0, -9.81));
}

// One generated function of (q, qd) or of q, writing N outputs.
template <int N, void (*F)(const double (&)[7], const double (&)[7], double (&)[N])>
void generated_q_qd(benchmark::State& st) {
  Inputs in;
  double out[N];
  for (auto _ : st) {
    F(in.q, in.qd, out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}

template <int N, void (*F)(const double (&)[7], double (&)[N])>
void generated_q(benchmark::State& st) {
  Inputs in;
  double out[N];
  for (auto _ : st) {
    F(in.q, out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}

// A generated function of (q, qd, qdd): the model-based threshold B_c (eq. 3.36) and the
// inverse dynamics.
template <int N, void (*F)(const double (&)[7], const double (&)[7], const double (&)[7], double (&)[N])>
void generated_q_qd_qdd(benchmark::State& st) {
  Inputs in;
  double out[N];
  for (auto _ : st) {
    F(in.q, in.qd, in.qdd, out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}

void Generated_ThreeCalls(benchmark::State& st) {  // p, C'qd and g by their own functions
  Inputs in;
  double p[7], c[7], g[7];
  for (auto _ : st) {
    gen::momentum(in.q, in.qd, p);
    gen::coriolis_transpose_qd(in.q, in.qd, c);
    gen::gravity(in.q, g);
    benchmark::DoNotOptimize(p);
    benchmark::DoNotOptimize(c);
    benchmark::DoNotOptimize(g);
    benchmark::ClobberMemory();
  }
}

// The integer-only twin of a (q, qd) or q function, on the same state in its Q formats.
struct FixedInputs {
  std::int32_t q[7], qd[7], qdd[7];
  FixedInputs() {
    Inputs in;
    for (int i = 0; i < 7; ++i) {
      q[i] = static_cast<std::int32_t>(std::llround(std::ldexp(in.q[i], gen::kAngleFrac)));
      qd[i] = static_cast<std::int32_t>(std::llround(std::ldexp(in.qd[i], gen::kQdFrac[i])));
      qdd[i] = static_cast<std::int32_t>(std::llround(std::ldexp(in.qdd[i], gen::kQddFrac[i])));
    }
  }
};

template <int N, void (*F)(const std::int32_t (&)[7], const std::int32_t (&)[7], const std::int32_t (&)[7],
                            std::int32_t (&)[N], tauguard::fx::Status&)>
void fixed_q_qd_qdd(benchmark::State& st) {
  FixedInputs in;
  std::int32_t out[N];
  tauguard::fx::Status status;
  for (auto _ : st) {
    F(in.q, in.qd, in.qdd, out, status);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
  if (status.saturated) st.SkipWithError("saturated");
}

template <int N, void (*F)(const std::int32_t (&)[7], const std::int32_t (&)[7], std::int32_t (&)[N], tauguard::fx::Status&)>
void fixed_q_qd(benchmark::State& st) {
  FixedInputs in;
  std::int32_t out[N];
  tauguard::fx::Status status;
  for (auto _ : st) {
    F(in.q, in.qd, out, status);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
  if (status.saturated) st.SkipWithError("saturated");
}

template <int N, void (*F)(const std::int32_t (&)[7], std::int32_t (&)[N], tauguard::fx::Status&)>
void fixed_q(benchmark::State& st) {
  FixedInputs in;
  std::int32_t out[N];
  tauguard::fx::Status status;
  for (auto _ : st) {
    F(in.q, out, status);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
  if (status.saturated) st.SkipWithError("saturated");
}

// KDL's calls; `which` bit 0 mass matrix, bit 1 Coriolis, bit 2 gravity.
template <int which>
void kdl(benchmark::State& st) {
  Inputs in;
  KDL::ChainDynParam dyn = kdl_dynamics();
  KDL::JntSpaceInertiaMatrix H(7);
  KDL::JntArray c(7), g(7);
  for (auto _ : st) {
    if (which & 1) dyn.JntToMass(in.kq, H);
    if (which & 2) dyn.JntToCoriolis(in.kq, in.kqd, c);
    if (which & 4) dyn.JntToGravity(in.kq, g);
    benchmark::DoNotOptimize(H.data.data());
    benchmark::DoNotOptimize(c.data.data());
    benchmark::DoNotOptimize(g.data.data());
    benchmark::ClobberMemory();
  }
}

}  // namespace

BENCHMARK(generated_q_qd<7, gen::momentum>)->Name("Generated_Momentum");
BENCHMARK(generated_q_qd<7, gen::coriolis_transpose_qd>)->Name("Generated_CoriolisTransposeQd");
BENCHMARK(generated_q<7, gen::gravity>)->Name("Generated_Gravity");
BENCHMARK(generated_q_qd<21, gen::observer_terms>)->Name("Generated_ObserverTerms");
BENCHMARK(Generated_ThreeCalls);
BENCHMARK(generated_q<49, gen::mass_matrix>)->Name("Generated_MassMatrix");
BENCHMARK(generated_q_qd_qdd<7, gen::model_band>)->Name("Generated_ModelBand");
BENCHMARK(generated_q_qd_qdd<7, gen::inverse_dynamics>)->Name("Generated_InverseDynamics");
BENCHMARK(fixed_q_qd<7, gen::momentum_fx>)->Name("Fixed_Momentum");
BENCHMARK(fixed_q_qd<7, gen::coriolis_transpose_qd_fx>)->Name("Fixed_CoriolisTransposeQd");
BENCHMARK(fixed_q<7, gen::gravity_fx>)->Name("Fixed_Gravity");
BENCHMARK(fixed_q_qd<21, gen::observer_terms_fx>)->Name("Fixed_ObserverTerms");
BENCHMARK(fixed_q<49, gen::mass_matrix_fx>)->Name("Fixed_MassMatrix");
BENCHMARK(fixed_q_qd_qdd<7, gen::model_band_fx>)->Name("Fixed_ModelBand");
BENCHMARK(fixed_q_qd_qdd<7, gen::inverse_dynamics_fx>)->Name("Fixed_InverseDynamics");
BENCHMARK(kdl<1>)->Name("Kdl_JntToMass");
BENCHMARK(kdl<2>)->Name("Kdl_JntToCoriolis");
BENCHMARK(kdl<4>)->Name("Kdl_JntToGravity");
BENCHMARK(kdl<7>)->Name("Kdl_ThreeCalls");
BENCHMARK_MAIN();
