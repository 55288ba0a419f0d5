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

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/firmware/detector/config.hpp"
#include "tauguard/firmware/detector/families.hpp"
#include "tauguard/formats/replay/replay_file.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/host_sim/scene/run_scene.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"
#include "tauguard/host_sim/scene/score.hpp"

namespace {

namespace rp = tauguard::replay;
namespace det = tauguard::detector;

template <int N>
class Recorder final : public tauguard::sim::DetectorTap<rp::Arith, N> {
 public:
  using ConfigT = typename rp::Layout<N>::ConfigT;
  using InputT = typename rp::Layout<N>::InputT;
  using OutputT = typename rp::Layout<N>::OutputT;
  void configured(const ConfigT& c) override { config = std::make_unique<ConfigT>(c); }
  void cycle(const InputT& in, const OutputT& out) override {
    inputs.push_back(in);
    outputs.push_back(out);
  }
  std::unique_ptr<ConfigT> config;
  std::vector<InputT> inputs;
  std::vector<OutputT> outputs;
};

constexpr const char* kUsage =
    "usage: tauguard-mcu-record SCENE.yaml INPUTS.tgin EXPECTED.tgout [--duration S] [--all-families [--without F]...]\n"
    "  Runs a scene through host_sim and records, through run_scene's detector tap, the\n"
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

// --duration S: seconds > 0.
double duration_s(const std::string& text) {
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(d > 0)) {
    throw tauguard::apps::UsageError("--duration: not a positive number: '" + text + "'");
  }
  return d;
}

// --without F: a threshold family's name.
std::string family_name(const std::string& name) {
  for (int f = 0; f < det::kNumFamilies; ++f) {
    if (name == tauguard::sim::column_name(f)) return name;
  }
  throw tauguard::apps::UsageError("--without: no threshold family named '" + name + "'");
}

// The command line as given; the three files are empty when missing.
struct RecordOptions {
  std::string scene_path, inputs_path, expected_path;
  double duration = 0;
  bool all_families = false;
  std::vector<std::string> without;
};

// Fills o; false after --help. Throws tauguard::apps::UsageError for a bad command line.
bool parse_command_line(int argc, char** argv, RecordOptions& o) {
  tauguard::apps::CommandLine cli("tauguard-mcu-record");
  CLI::App& app = cli.app();
  app.add_option("scene", o.scene_path);
  app.add_option("inputs", o.inputs_path);
  app.add_option("expected", o.expected_path);
  app.add_option_function<std::string>("--duration", [&](const std::string& v) { o.duration = duration_s(v); });
  app.add_flag("--all-families", o.all_families);
  tauguard::apps::repeatable(app.add_option_function<std::vector<std::string>>("--without", [&](const std::vector<std::string>& names) {
    for (const std::string& name : names) o.without.push_back(family_name(name));
  }));
  return cli.parse(argc, argv);
}

}  // namespace

int main(int argc, char** argv) {
  RecordOptions o;
  try {
    if (!parse_command_line(argc, argv, o)) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  } catch (const tauguard::apps::UsageError& e) {
    return tauguard::apps::usage_error("tauguard-mcu-record", e.what());
  }
  if (o.expected_path.empty()) return usage();
  if (!o.without.empty() && !o.all_families) {
    std::fprintf(stderr, "tauguard-mcu-record: --without needs --all-families\n");
    return 2;
  }
  try {
    tauguard::sim::SceneSpec scene = tauguard::sim::load_scene(o.scene_path);
    // The image is built for one robot (toolchain/mcu, TAUGUARD_MCU_ROBOT); the file says
    // how many joints, and the image refuses a file of another layout.
    const int dof = tauguard::robot::load(scene.robot_file).dof();
    if (o.all_families) {
      scene.families.clear();
      for (int f = 0; f < det::kNumFamilies; ++f) {
        const std::string name = tauguard::sim::column_name(f);
        std::vector<int> joints;
        for (int j = 1; j <= dof; ++j) joints.push_back(j);
        if (std::find(o.without.begin(), o.without.end(), name) == o.without.end()) scene.families[name] = joints;
      }
    }
    const std::size_t cycles = rp::with_joints(dof, [&]<int N>() {
      Recorder<N> recorder;
      tauguard::sim::RunOptions options;
      options.record_trace = false;
      options.progress = false;
      options.duration_s = o.duration;
      options.detector_tap = &recorder;
      tauguard::sim::run_scene(scene, options);
      if (!recorder.config) throw std::runtime_error(scene.file + ": the detector tap saw no configuration");
      rp::write_inputs<N>(o.inputs_path, *recorder.config, recorder.inputs);
      rp::write_outputs<N>(o.expected_path, rp::make_header<N>(static_cast<std::uint32_t>(recorder.outputs.size())),
                           recorder.outputs, {});
      return recorder.inputs.size();
    });
    std::printf("recorded %s: %zu cycles of %g s (%s families) -> %s, %s\n", scene.name.c_str(), cycles,
                scene.control_period_s, o.all_families ? (o.without.empty() ? "all" : "all but the --without") : "the scene's",
                o.inputs_path.c_str(), o.expected_path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-mcu-record: %s\n", e.what());
    return 1;
  }
}
