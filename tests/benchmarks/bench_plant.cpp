// Timing of the plant's hot path: forward dynamics (ABA), inverse dynamics (RNEA) and one
// Plant::step (one control period at the default sub-steps, i.e. 4 x substeps + 1 ABA
// calls plus friction and sensors) for the LWR (1 ms) and the PUMA (3 ms).
#include <benchmark/benchmark.h>

#include <random>

#include "tauguard/host_sim/plant/plant.hpp"
#include "tauguard/formats/robot/load.hpp"

namespace {

using tauguard::sim::Vec;

tauguard::robot::RobotDescription robot(int which) {
  return tauguard::robot::load_yaml(std::string(TAUGUARD_SOURCE_DIR) + (which == 0 ? "/robots/lwr4.yaml" : "/robots/puma560.yaml"));
}

Vec random_vec(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(-1, 1);
  Vec v(n);
  for (int i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

void BM_ForwardDynamics(benchmark::State& state) {
  const auto r = robot(static_cast<int>(state.range(0)));
  const tauguard::sim::RigidBody body(r);
  std::mt19937_64 rng(1);
  const Vec q = random_vec(rng, r.dof()), qd = random_vec(rng, r.dof()), tau = random_vec(rng, r.dof());
  for (auto _ : state) {
    Vec qdd = body.forward_dynamics(q, qd, tau);
    benchmark::DoNotOptimize(qdd);
  }
  state.SetLabel(r.name);
}

void BM_InverseDynamics(benchmark::State& state) {
  const auto r = robot(static_cast<int>(state.range(0)));
  const tauguard::sim::RigidBody body(r);
  std::mt19937_64 rng(2);
  const Vec q = random_vec(rng, r.dof()), qd = random_vec(rng, r.dof()), qdd = random_vec(rng, r.dof());
  for (auto _ : state) {
    Vec tau = body.inverse_dynamics(q, qd, qdd);
    benchmark::DoNotOptimize(tau);
  }
  state.SetLabel(r.name);
}

void BM_PlantStep(benchmark::State& state) {
  const auto r = robot(static_cast<int>(state.range(0)));
  tauguard::sim::PlantOptions o;
  o.control_period_s = state.range(0) == 0 ? 1e-3 : 3e-3;
  o.sensors.torque_sensor.noise_stddev = Vec::Constant(r.dof(), 0.05);
  tauguard::sim::Plant plant(r, o);
  std::mt19937_64 rng(3);
  plant.reset(random_vec(rng, r.dof()), Vec::Zero(r.dof()));
  for (auto _ : state) {
    // Gravity compensation keeps the state bounded however many iterations run.
    plant.step(plant.model().gravity(plant.q()), nullptr);
    benchmark::DoNotOptimize(plant.measure());
  }
  state.SetLabel(r.name + ", " + std::to_string(o.substeps) + " substeps of " +
                 std::to_string(plant.substep_s() * 1e3) + " ms");
}

}  // namespace

BENCHMARK(BM_ForwardDynamics)->Arg(0)->Arg(1);
BENCHMARK(BM_InverseDynamics)->Arg(0)->Arg(1);
BENCHMARK(BM_PlantStep)->Arg(0)->Arg(1);
BENCHMARK_MAIN();
