// Host time per Detector::step() of one robot of the build (TAUGUARD_BENCH_ROBOT, a robot of
// the registry: tests/CMakeLists.txt makes bench_step_<robot> for each), fixed point and its
// double twin, with every family enabled on every joint; and, with --replay, the same inputs
// as an MCU replay recording (formats/replay: the inputs with their Config, and the host's
// fixed-point outputs), for the robot's image under QEMU (toolchain/scaling.sh,
// docs/results/scaling.md). Compiles only that robot's generated model, not the others';
// bench_step_fixed_<robot> (TAUGUARD_BENCH_DOUBLE 0) only its fixed-point part, whose
// compile grows far slower with the joint count than that of the double <robot>_model.cpp
// with its regressors (docs/results/scaling.md), and times the fixed-point step alone.
//
// The configuration is the robot's own defaults (its detector file: friction, limits,
// monitors) with the settings of bench_detector for every robot alike: 1 kHz, the angles
// differentiated through the 5th-order 20 Hz Butterworth filters, torque sensors, every
// family on every joint with placeholder band values. The motion: every joint a cosine of
// 0.2 rad about its range's middle (less where half its velocity or acceleration limit
// needs it), periods 4, 2 and 1.33 s, the torques its inverse dynamics computed by orocos KDL
// from the description (tests/support/kdl_reference; the same in both programs).
// A benchmark, not a test: the time moves with the machine's load.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "tauguard/firmware/detector/detector.hpp"
#include "tauguard/firmware/generated/filters/butterworth5_20hz_1khz.hpp"
#include "tauguard/formats/replay/replay_file.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "support/detector_harness.hpp"
#include "support/kdl_reference.hpp"

#include TAUGUARD_BENCH_ROBOT_HEADER  // "<robot>/<robot>_detector.hpp"

namespace {

using namespace tauguard::detector;
namespace robot_ns = tauguard::detector::robots::TAUGUARD_BENCH_ROBOT;
template <class Arith>
using Model = tauguard::detector::models::TAUGUARD_BENCH_ROBOT::Model<Arith>;
constexpr int kN = robot_ns::kDof;
constexpr int kSamples = 4000;

std::unique_ptr<Parameters<kN>> parameters() {
  auto p = std::make_unique<Parameters<kN>>(robot_ns::kDefaults);
  p->sample_time = 1e-3;
  p->use_module_velocity = p->use_module_acceleration = false;
  p->velocity_filter = p->acceleration_filter = tauguard::generated::filters::kButterworth5_20Hz1Khz;
  p->has_torque_sensors = true;
  tauguard::test::enable_every_family(*p);
  return p;
}

template <class Arith>
std::vector<Input<Arith, kN>> inputs(const Parameters<kN>& p, const tauguard::test::KdlReference& kdl) {
  std::vector<Input<Arith, kN>> v(kSamples);
  for (int k = 0; k < kSamples; ++k) {
    const double t = k * 1e-3;
    Eigen::VectorXd q(kN), qd(kN), qdd(kN);
    for (int j = 0; j < kN; ++j) {
      // Periodic over the kSamples inputs, so that replaying them in a loop is a smooth motion.
      const double w = 2 * M_PI * (1 + j % 3) / (kSamples * 1e-3);
      const double mid = 0.5 * (p.position_min[j] + p.position_max[j]);
      // 0.2 rad, or less where half the joint's velocity or acceleration limit needs it.
      const double amp = std::min({0.2, 0.5 * p.velocity_max[j] / w, 0.5 * p.acceleration_max[j] / (w * w)});
      q[j] = mid + amp * std::cos(w * t);  // at rest at t = 0, where the filters start
      qd[j] = -amp * w * std::sin(w * t);
      qdd[j] = -amp * w * w * std::cos(w * t);
    }
    const Eigen::VectorXd tau = kdl.inverse_dynamics(q, qd, qdd);
    for (int j = 0; j < kN; ++j) {
      v[k].sequence = static_cast<std::uint32_t>(k);
      v[k].q[j] = Arith::angle(q[j]);
      v[k].tau_m[j] = v[k].tau_s[j] = Arith::signal(tau[j]);
    }
  }
  return v;
}

// Median over `runs` of the mean time per step of `steps` steps, ns; the detector's latched
// fault bits after them.
template <class Arith>
double time_per_step(const Parameters<kN>& p, const std::vector<Input<Arith, kN>>& in_, int runs, long steps,
                     unsigned& faults) {
  const auto cfg = std::make_unique<Config<Arith, kN>>(quantize<Arith>(p));
  auto det = std::make_unique<Detector<Arith, Model<Arith>>>(*cfg);
  auto in = in_;
  std::uint32_t seq = 0;
  std::size_t k = 0;
  std::vector<double> ns;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (long s = 0; s < steps; ++s) {
      in[k].sequence = seq++;
      const auto& out = det->step(in[k]);
      asm volatile("" : : "r"(&out) : "memory");
      k = (k + 1) % in.size();
    }
    const auto t1 = std::chrono::steady_clock::now();
    ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(steps));
  }
  faults = det->output().latched_faults;
  std::sort(ns.begin(), ns.end());
  return ns[ns.size() / 2];
}

void write_replay(const Parameters<kN>& p, const std::vector<Input<FixedArith, kN>>& all, const std::string& stem,
                  int cycles) {
  const auto cfg = std::make_unique<Config<FixedArith, kN>>(quantize<FixedArith>(p));
  auto det = std::make_unique<Detector<FixedArith, Model<FixedArith>>>(*cfg);
  auto in = all;
  in.resize(static_cast<std::size_t>(cycles));
  std::vector<Output<FixedArith, kN>> out;
  for (const auto& i : in) out.push_back(det->step(i));
  namespace rp = tauguard::replay;
  rp::write_inputs<kN>(stem + ".tgin", *cfg, in);
  rp::write_outputs<kN>(stem + ".expected.tgout", rp::make_header<kN>(static_cast<std::uint32_t>(out.size())), out, {});
}

constexpr const char* kUsage =
    "usage: bench_step_<robot> --description FILE [--runs R] [--steps S] [--replay STEM --cycles C]\n"
    "\n"
    "Host time per detector step of the robot this program is built for (fixed point and\n"
    "double, or bench_step_fixed_<robot> fixed point only; every family on every joint; the\n"
    "median of R runs (default 5) of S steps each (default 20000)), on inputs whose torques\n"
    "are the inverse dynamics of the robot's description FILE (orocos KDL). With --replay,\n"
    "also writes STEM.tgin and STEM.expected.tgout: the first C\n"
    "cycles (default 2000) as an MCU replay recording (docs/mcu.md).\n"
    "Prints one line: robot, joints, fixed ns/step, double ns/step, the latched fault bits of\n"
    "each (0: none).\n";

}  // namespace

int main(int argc, char** argv) {
  int runs = 5, cycles = 2000;
  long steps = 20000;
  std::string replay, description;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (i + 1 >= argc || (a != "--runs" && a != "--steps" && a != "--replay" && a != "--cycles" && a != "--description")) {
      std::fprintf(stderr, "bench_step_%s: bad argument '%s'\n%s", robot_ns::kName, a.c_str(), kUsage);
      return 2;
    }
    const std::string v = argv[++i];
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (a == "--replay") {
      replay = v;
    } else if (a == "--description") {
      description = v;
    } else if (*end != 0 || n < 1) {
      std::fprintf(stderr, "bench_step_%s: %s: not a positive integer: '%s'\n", robot_ns::kName, a.c_str(), v.c_str());
      return 2;
    } else if (a == "--runs") {
      runs = static_cast<int>(n);
    } else if (a == "--steps") {
      steps = n;
    } else {
      cycles = static_cast<int>(std::min(n, static_cast<long>(kSamples)));
    }
  }
  if (description.empty()) {
    std::fprintf(stderr, "bench_step_%s: --description FILE is required\n%s", robot_ns::kName, kUsage);
    return 2;
  }
  try {
    const tauguard::robot::RobotDescription robot = tauguard::robot::load(description);
    if (robot.dof() != kN) {
      throw std::runtime_error(description + ": " + std::to_string(robot.dof()) + " joints, but robot " +
                               robot_ns::kName + " has " + std::to_string(kN));
    }
    const tauguard::test::KdlReference kdl(robot);
    const auto p = parameters();
    const auto fixed_inputs = inputs<FixedArith>(*p, kdl);
    unsigned fixed_faults = 0;
    const double fixed_ns = time_per_step<FixedArith>(*p, fixed_inputs, runs, steps, fixed_faults);
#if TAUGUARD_BENCH_DOUBLE
    unsigned double_faults = 0;
    const double double_ns = time_per_step<DoubleArith>(*p, inputs<DoubleArith>(*p, kdl), runs, steps, double_faults);
    const std::string double_text = std::to_string(double_ns) + " double_faults " + std::to_string(double_faults);
#else
    const std::string double_text = "none double_faults none";
#endif
    if (!replay.empty()) write_replay(*p, fixed_inputs, replay, cycles);
    std::printf("robot %s joints %d fixed_ns %.1f fixed_faults %u double_ns %s\n", robot_ns::kName, kN, fixed_ns,
                fixed_faults, double_text.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_step_%s: %s\n", robot_ns::kName, e.what());
    return 1;
  }
  return 0;
}
