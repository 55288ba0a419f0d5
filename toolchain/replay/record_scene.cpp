// tauguard-mcu-record SCENE.yaml INPUTS.tgin EXPECTED.tgout [--duration S] [--all-families]
// The host half of the target-in-the-loop check (docs/mcu.md): runs a scene through host_sim
// (run_scene, with its tauguard-log-1 log of what the detector's Input receives each cycle),
// rebuilds each cycle's Input from the log exactly as run_scene fills it, steps the host
// build of the fixed-point LWR detector over them, and writes
//   INPUTS.tgin     the quantised Config and every Input, for the image (replay_main.cpp)
//   EXPECTED.tgout  every Output of the host build, for tauguard-mcu-compare
// The log's numbers are written shortest-round-trip (std::to_chars), so the doubles read
// back are the ones run_scene quantised and the Inputs are bit for bit the scene's.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "detector/config.hpp"
#include "detector/detector.hpp"
#include "detector/models/lwr4.hpp"
#include "log/log_reader.hpp"
#include "replay/replay_file.hpp"
#include "replay/scene_parameters.hpp"
#include "scene/run_scene.hpp"
#include "scene/scene_spec.hpp"

namespace {

namespace rp = tauguard::replay;
namespace det = tauguard::detector;
using Detector = det::Detector<rp::Arith, det::models::lwr4::Model<rp::Arith>>;

// The Inputs of run_scene's loop (host_sim/scene/run_scene.cpp): sequence k + 1, the encoder
// angles in Q28, the motor torques and (if fitted) the joint torque sensors in Q20.
std::vector<rp::InputT> inputs_from_log(const tauguard::calibration::Log& log) {
  std::vector<rp::InputT> inputs(static_cast<std::size_t>(log.rows()));
  const int n = log.dof();
  for (int k = 0; k < log.rows(); ++k) {
    rp::InputT& in = inputs[static_cast<std::size_t>(k)];
    in.sequence = static_cast<std::uint32_t>(k + 1);
    for (int j = 0; j < n; ++j) {
      const auto i = static_cast<std::size_t>(k * n + j);
      in.q[j] = rp::Arith::angle(log.q[i]);
      in.tau_m[j] = rp::Arith::signal(log.tau_m[i]);
      in.tau_s[j] = rp::Arith::signal(log.tau_s.empty() ? 0.0 : log.tau_s[i]);
    }
  }
  return inputs;
}

int usage() {
  std::fprintf(stderr, "usage: tauguard-mcu-record SCENE.yaml INPUTS.tgin EXPECTED.tgout [--duration S] [--all-families]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) return usage();
  const std::string scene_path = argv[1], inputs_path = argv[2], expected_path = argv[3];
  double duration = 0;
  bool all_families = false;
  for (int a = 4; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--duration" && a + 1 < argc) {
      duration = std::atof(argv[++a]);
    } else if (arg == "--all-families") {
      all_families = true;
    } else {
      return usage();
    }
  }
  try {
    const tauguard::sim::SceneSpec scene = tauguard::sim::load_scene(scene_path);
    auto params = std::make_unique<det::Parameters<7>>(rp::scene_parameters(scene, all_families));
    const std::string log_path = inputs_path + ".log.csv";
    tauguard::sim::RunOptions options;
    options.record_trace = false;
    options.progress = false;
    options.duration_s = duration;
    options.log_file = log_path;
    tauguard::sim::run_scene(scene, options);

    tauguard::calibration::LogReadOptions read_options;
    read_options.robot = "lwr4";
    read_options.min_rows = 1;
    const tauguard::calibration::Log log = tauguard::calibration::read_log(log_path, read_options);
    std::filesystem::remove(log_path);
    const std::vector<rp::InputT> inputs = inputs_from_log(log);

    const auto config = std::make_unique<rp::ConfigT>(det::quantize<rp::Arith>(*params));
    const auto detector = std::make_unique<Detector>(*config);
    std::vector<rp::OutputT> outputs;
    outputs.reserve(inputs.size());
    for (const rp::InputT& in : inputs) outputs.push_back(detector->step(in));

    rp::write_inputs(inputs_path, *config, inputs);
    rp::write_outputs(expected_path, rp::make_header(static_cast<std::uint32_t>(outputs.size())), outputs, {});
    std::printf("recorded %s: %zu cycles of %g s (%s families) -> %s, %s\n", scene.name.c_str(), inputs.size(),
                scene.control_period_s, all_families ? "all" : "the scene's", inputs_path.c_str(), expected_path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-mcu-record: %s\n", e.what());
    return 1;
  }
}
