// tauguard-mcu-icount SHIFT OUTPUTS.tgout...
// Instructions per detector step from an image's replay outputs recorded under
// qemu-system-arm -icount shift=SHIFT: every instruction then lasts 2^SHIFT ns of virtual
// time and the CMSDK timer counts 25 MHz (40 ns) ticks, so instructions = ticks * 40 / 2^SHIFT
// (../shared/design/ARCHITECTURE.md), less the measurement's own cost (the header's
// timer_overhead, an empty call timed the same way). Prints one line per file: the whole
// step's min, median, p99, max and mean; for the stages image also the medians of the
// generated model's function (observer_terms_fx, or observer_and_model_terms_fx with the
// model-based family) and of the rest of the step (the detector's own code), and a second
// line with the medians of the detector's stages (detector/stage_probe.hpp; "observers"
// there is its own code, the model function taken out). A stage's
// ticks include one timer read (a few instructions); the stages image's whole step is the
// plain image's plus those reads.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/formats/replay/replay_file.hpp"

namespace {

struct Summary {
  double min = 0, median = 0, p99 = 0, max = 0, mean = 0;
};

Summary summarise(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  const auto at = [&](double q) { return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))]; };
  return {v.front(), at(0.5), at(0.99), v.back(), sum / static_cast<double>(v.size())};
}

constexpr const char* kUsage =
    "Usage: tauguard-mcu-icount SHIFT OUTPUTS.tgout...\n\n"
    "Instructions per detector step from an image's replay outputs recorded under\nqemu-system-arm -icount shift=SHIFT: per file the step's min, median, p99, max and mean,\nand for the stages image the medians of the model's function, the rest and each stage\n(docs/mcu.md).\nExit status: 0 done; 1 a run-time failure; 2 a bad command line or file.\n";

// A missing argument: the usage line on stderr, exit status 2.
int usage() {
  std::fprintf(stderr, "usage: tauguard-mcu-icount SHIFT OUTPUTS.tgout...\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tauguard::replay;
  std::string shift_text;
  std::vector<std::string> files;
  try {
    tauguard::apps::CommandLine cli("tauguard-mcu-icount");
    cli.app().add_option("shift", shift_text);
    cli.app().add_option("outputs", files);
    if (!cli.parse(argc, argv)) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (files.empty()) return usage();
  } catch (const tauguard::apps::UsageError& e) {
    return tauguard::apps::usage_error("tauguard-mcu-icount", e.what());
  }
  const int shift = std::atoi(shift_text.c_str());
  if (shift < 0 || shift > 10) {
    std::fprintf(stderr, "tauguard-mcu-icount: SHIFT must be in 0..10\n");
    return 2;
  }
  const double per_tick = 40.0 / static_cast<double>(1 << shift);
  std::printf("%-12s %8s %9s %9s %9s %9s %9s | %s\n", "board", "steps", "min", "median", "p99", "max", "mean",
              "medians: observer_terms observer_and_model_terms rest");
  try {
    for (const std::string& file : files) {
      const OutputFile f = read_outputs(file);
      if (f.ticks.empty()) throw std::runtime_error(file + ": no steps");
      const double overhead = static_cast<double>(f.header.timer_overhead);
      // A stage's ticks, in instructions, less one measurement's cost where it was measured.
      const auto insns = [&](std::uint32_t ticks) {
        return ticks == 0 ? 0.0 : (static_cast<double>(ticks) - overhead) * per_tick;
      };
      std::vector<double> step, obs, all, rest;
      std::vector<double> stage[tauguard::detector::kNumStages];
      bool stages = false;
      for (const StepTicks& t : f.ticks) {
        step.push_back(insns(t.step));
        obs.push_back(insns(t.observer_terms));
        all.push_back(insns(t.observer_and_model_terms));
        rest.push_back(step.back() - obs.back() - all.back());
        stages = stages || t.observer_terms != 0 || t.observer_and_model_terms != 0;
        for (int k = 0; k < tauguard::detector::kNumStages; ++k) {
          double v = static_cast<double>(t.stage[k]) * per_tick;
          if (k == static_cast<int>(tauguard::detector::Stage::kObservers)) v -= obs.back() + all.back();
          stage[k].push_back(v);
        }
      }
      const Summary s = summarise(step);
      std::printf("%-12s %8zu %9.0f %9.0f %9.0f %9.0f %9.0f |", f.header.board, step.size(), s.min, s.median, s.p99,
                  s.max, s.mean);
      if (stages) {
        std::printf(" %9.0f %9.0f %9.0f", summarise(obs).median, summarise(all).median, summarise(rest).median);
      }
      std::printf("\n");
      if (stages) {
        static constexpr const char* kNames[tauguard::detector::kNumStages] = {
            "monitor", "estimate", "observers", "constant", "model_based", "velocity", "time_variant", "crossings",
            "decision"};
        std::printf("%-12s   stage medians:", "");
        for (int k = 0; k < tauguard::detector::kNumStages; ++k) {
          std::printf(" %s %.0f", kNames[k], summarise(stage[k]).median);
        }
        std::printf("\n");
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-mcu-icount: %s\n", e.what());
    return 2;
  }
  return 0;
}
