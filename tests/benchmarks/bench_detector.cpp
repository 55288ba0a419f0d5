// Host time per Detector::step() for the LWR, fixed point and its double twin: with every
// family enabled, and with every family but the model-based one (whose generated band is
// most of the cost). A benchmark, not a test: build/release/tests/bench_detector
// (docs/results/figures.md records its output with the machine and date).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "tauguard/firmware/detector/detector.hpp"
#include "lwr4/lwr4_detector.hpp"
#include "tauguard/firmware/generated/filters/butterworth5_20hz_1khz.hpp"
#include "support/detector_harness.hpp"
#include "support/robots.hpp"

namespace {

using namespace tauguard::detector;
constexpr int kN = 7;
constexpr int kSamples = 4000;

std::unique_ptr<Parameters<kN>> parameters(bool model_based) {
  auto p = tauguard::test::base_parameters_for<kN>(tauguard::test::shipped_robot("lwr4"), 1e-3, 20.0);
  p->use_module_velocity = p->use_module_acceleration = false;
  p->velocity_filter = p->acceleration_filter = tauguard::generated::filters::kButterworth5_20Hz1Khz;
  p->has_torque_sensors = true;
  for (int j = 0; j < kN; ++j) {
    p->motor_friction[j] = {.kind = FrictionKind::kCoulombViscous, .coulomb_plus = 0.3, .coulomb_minus = -0.3};
    p->link_friction[j] = {.kind = FrictionKind::kLuGre, .sigma0 = 2000, .sigma1 = 5, .sigma2 = 0.05, .fc = 0.4,
                           .fs = 0.5, .alpha = 20};
  }
  tauguard::test::enable_every_family(*p, model_based);
  return p;
}

template <class Arith>
std::vector<Input<Arith, kN>> inputs() {
  std::vector<Input<Arith, kN>> v(kSamples);
  for (int k = 0; k < kSamples; ++k) {
    const double t = k * 1e-3;
    double q[kN], qd[kN], qdd[kN], tau[kN];
    // Periodic over the kSamples inputs, so that replaying them in a loop is a smooth motion.
    for (int j = 0; j < kN; ++j) {
      const double w = 2 * M_PI * (1 + j % 3) / (kSamples * 1e-3);
      q[j] = 0.2 * std::cos(w * t) - 0.3;  // at rest at t = 0, where the filters start
      qd[j] = -0.2 * w * std::sin(w * t);
      qdd[j] = -0.2 * w * w * std::cos(w * t);
    }
    tauguard::generated::lwr4::inverse_dynamics(q, qd, qdd, tau);
    for (int j = 0; j < kN; ++j) {
      v[k].q[j] = Arith::angle(q[j]);
      v[k].tau_m[j] = v[k].tau_s[j] = Arith::signal(tau[j]);
    }
  }
  return v;
}

template <class Arith>
void BM_Step(benchmark::State& state) {
  const auto p = parameters(state.range(0) != 0);
  const auto cfg = std::make_unique<Config<Arith, kN>>(quantize<Arith>(*p));
  auto det = std::make_unique<Detector<Arith, models::lwr4::Model<Arith>>>(*cfg);
  auto in = inputs<Arith>();
  std::uint32_t seq = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    in[k].sequence = seq++;
    benchmark::DoNotOptimize(det->step(in[k]));
    k = (k + 1) % in.size();
  }
  if (det->output().latched_faults != 0) {
    state.SkipWithError(("the detector reported fault bits " + std::to_string(det->output().latched_faults)).c_str());
  }
}

BENCHMARK(BM_Step<FixedArith>)->ArgName("model_based")->Arg(0)->Arg(1);
BENCHMARK(BM_Step<DoubleArith>)->ArgName("model_based")->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
