// tauguard-mcu-record SCENE.yaml INPUTS.tgin EXPECTED.tgout [--duration S] [--all-families [--without F]...]
// The host half of the target-in-the-loop check (docs/mcu.md): runs a scene through host_sim
// and takes, through run_scene's detector tap, the scene's own quantised Config and every
// cycle's Input and Output of host_sim's fixed-point LWR detector, and writes
//   INPUTS.tgin     the Config and every Input, for the image (replay_main.cpp)
//   EXPECTED.tgout  every Output of the host build, for tauguard-mcu-compare
// --all-families runs the scene with every family watching every joint; --without F leaves
// family F out of those (for example model_based: the goal without it).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/firmware/detector/config.hpp"
#include "tauguard/firmware/detector/families.hpp"
#include "tauguard/formats/replay/replay_file.hpp"
#include "tauguard/host_sim/scene/run_scene.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"
#include "tauguard/host_sim/scene/score.hpp"

namespace {

namespace rp = tauguard::replay;
namespace det = tauguard::detector;

class Recorder final : public tauguard::sim::DetectorTap<rp::Arith, 7> {
 public:
  void configured(const rp::ConfigT& c) override { config = std::make_unique<rp::ConfigT>(c); }
  void cycle(const rp::InputT& in, const rp::OutputT& out) override {
    inputs.push_back(in);
    outputs.push_back(out);
  }
  std::unique_ptr<rp::ConfigT> config;
  std::vector<rp::InputT> inputs;
  std::vector<rp::OutputT> outputs;
};

constexpr const char* kUsage =
    "usage: tauguard-mcu-record SCENE.yaml INPUTS.tgin EXPECTED.tgout [--duration S] [--all-families [--without F]...]\n"
    "  Runs an LWR scene through host_sim and records, through run_scene's detector tap, the\n"
    "  scene's quantised Config and every cycle's Input (INPUTS.tgin, for the firmware image)\n"
    "  and the host build's Output (EXPECTED.tgout, for tauguard-mcu-compare; docs/mcu.md).\n"
    "  --duration S     simulate S seconds instead of the scene's duration\n"
    "  --all-families   every threshold family watches every joint\n"
    "  --without F      with --all-families: except family F (constant, constant_sensor, model_based,\n"
    "                   velocity, velocity_sensor, time_variant); may be repeated\n";

int usage() {
  std::fputs(kUsage, stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (argc < 4) return usage();
  const std::string scene_path = argv[1], inputs_path = argv[2], expected_path = argv[3];
  double duration = 0;
  bool all_families = false;
  std::vector<std::string> without;
  for (int a = 4; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--duration" && a + 1 < argc) {
      char* end = nullptr;
      duration = std::strtod(argv[++a], &end);
      if (end == argv[a] || *end != '\0' || !(duration > 0)) {
        std::fprintf(stderr, "tauguard-mcu-record: --duration: not a positive number: '%s'\n", argv[a]);
        return 2;
      }
    } else if (arg == "--all-families") {
      all_families = true;
    } else if (arg == "--without" && a + 1 < argc) {
      const std::string name = argv[++a];
      bool known = false;
      for (int f = 0; f < det::kNumFamilies; ++f) known = known || name == tauguard::sim::column_name(f);
      if (!known) {
        std::fprintf(stderr, "tauguard-mcu-record: --without: no threshold family named '%s'\n", name.c_str());
        return 2;
      }
      without.push_back(name);
    } else {
      return usage();
    }
  }
  if (!without.empty() && !all_families) {
    std::fprintf(stderr, "tauguard-mcu-record: --without needs --all-families\n");
    return 2;
  }
  try {
    tauguard::sim::SceneSpec scene = tauguard::sim::load_scene(scene_path);
    if (scene.robot != "lwr4") throw std::runtime_error(scene.file + ": the replay image carries the LWR's detector, not '" + scene.robot + "'");
    if (all_families) {
      scene.families.clear();
      for (int f = 0; f < det::kNumFamilies; ++f) {
        const std::string name = tauguard::sim::column_name(f);
        if (std::find(without.begin(), without.end(), name) == without.end()) scene.families[name] = {1, 2, 3, 4, 5, 6, 7};
      }
    }
    Recorder recorder;
    tauguard::sim::RunOptions options;
    options.record_trace = false;
    options.progress = false;
    options.duration_s = duration;
    options.detector_tap = &recorder;
    tauguard::sim::run_scene(scene, options);
    const rp::ConfigT* config = recorder.config.get();
    const std::vector<rp::InputT>& inputs = recorder.inputs;
    const std::vector<rp::OutputT>& outputs = recorder.outputs;

    rp::write_inputs(inputs_path, *config, inputs);
    rp::write_outputs(expected_path, rp::make_header(static_cast<std::uint32_t>(outputs.size())), outputs, {});
    std::printf("recorded %s: %zu cycles of %g s (%s families) -> %s, %s\n", scene.name.c_str(), inputs.size(),
                scene.control_period_s, all_families ? (without.empty() ? "all" : "all but the --without") : "the scene's",
                inputs_path.c_str(), expected_path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-mcu-record: %s\n", e.what());
    return 1;
  }
}
