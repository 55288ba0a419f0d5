// Host time per call of the generated double model functions of the LWR beside orocos
// KDL's ChainDynParam on the same inputs in the same run. A benchmark, not a test: run
//   build/release/tests/bench_model
#include <benchmark/benchmark.h>

#include <kdl/chaindynparam.hpp>
#include <random>

#include "lwr4/lwr4_model.hpp"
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
      qdd[i] = u(rng);
      kq(static_cast<unsigned>(i)) = q[i];
      kqd(static_cast<unsigned>(i)) = qd[i];
    }
  }
};

const KDL::Chain& chain() {
  static const KDL::Chain c = tauguard::test::to_kdl_chain(tauguard::test::shipped_robot("lwr4"));
  return c;
}

void Generated_Momentum(benchmark::State& st) {
  Inputs in;
  double out[7];
  for (auto _ : st) {
    gen::momentum(in.q, in.qd, out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}
void Generated_CoriolisTransposeQd(benchmark::State& st) {
  Inputs in;
  double out[7];
  for (auto _ : st) {
    gen::coriolis_transpose_qd(in.q, in.qd, out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}
void Generated_Gravity(benchmark::State& st) {
  Inputs in;
  double out[7];
  for (auto _ : st) {
    gen::gravity(in.q, out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}
void Generated_ObserverTerms(benchmark::State& st) {  // [p; C'qd; g] in one generated function
  Inputs in;
  double out[21];
  for (auto _ : st) {
    gen::observer_terms(in.q, in.qd, out);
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
void Generated_MassMatrix(benchmark::State& st) {
  Inputs in;
  double out[49];
  for (auto _ : st) {
    gen::mass_matrix(in.q, out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}
void Kdl_JntToMass(benchmark::State& st) {
  Inputs in;
  KDL::ChainDynParam dyn(chain(), KDL::Vector(0, 0, -9.81));
  KDL::JntSpaceInertiaMatrix H(7);
  for (auto _ : st) {
    dyn.JntToMass(in.kq, H);
    benchmark::DoNotOptimize(H.data.data());
    benchmark::ClobberMemory();
  }
}
void Kdl_JntToCoriolis(benchmark::State& st) {
  Inputs in;
  KDL::ChainDynParam dyn(chain(), KDL::Vector(0, 0, -9.81));
  KDL::JntArray c(7);
  for (auto _ : st) {
    dyn.JntToCoriolis(in.kq, in.kqd, c);
    benchmark::DoNotOptimize(c.data.data());
    benchmark::ClobberMemory();
  }
}
void Kdl_ThreeCalls(benchmark::State& st) {  // KDL's mass matrix, Coriolis and gravity, as an observer needs
  Inputs in;
  KDL::ChainDynParam dyn(chain(), KDL::Vector(0, 0, -9.81));
  KDL::JntSpaceInertiaMatrix H(7);
  KDL::JntArray c(7), g(7);
  for (auto _ : st) {
    dyn.JntToMass(in.kq, H);
    dyn.JntToCoriolis(in.kq, in.kqd, c);
    dyn.JntToGravity(in.kq, g);
    benchmark::DoNotOptimize(H.data.data());
    benchmark::DoNotOptimize(c.data.data());
    benchmark::DoNotOptimize(g.data.data());
    benchmark::ClobberMemory();
  }
}
void Kdl_JntToGravity(benchmark::State& st) {
  Inputs in;
  KDL::ChainDynParam dyn(chain(), KDL::Vector(0, 0, -9.81));
  KDL::JntArray g(7);
  for (auto _ : st) {
    dyn.JntToGravity(in.kq, g);
    benchmark::DoNotOptimize(g.data.data());
    benchmark::ClobberMemory();
  }
}

}  // namespace

BENCHMARK(Generated_Momentum);
BENCHMARK(Generated_CoriolisTransposeQd);
BENCHMARK(Generated_Gravity);
BENCHMARK(Generated_ObserverTerms);
BENCHMARK(Generated_ThreeCalls);
BENCHMARK(Generated_MassMatrix);
BENCHMARK(Kdl_JntToMass);
BENCHMARK(Kdl_JntToCoriolis);
BENCHMARK(Kdl_JntToGravity);
BENCHMARK(Kdl_ThreeCalls);
BENCHMARK_MAIN();
