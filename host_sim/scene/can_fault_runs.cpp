#include "tauguard/host_sim/scene/can_fault_runs.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace tauguard::sim {

CanFaultRuns run_can_fault_campaign(const SceneSpec& scene, RunOptions options, int per_kind, std::uint64_t seed) {
  CanFaultSchedule schedule(per_kind, seed);
  options.bus = SensorBus::kCan;
  options.can_faults = &schedule;
  CanFaultRuns out;
  std::vector<ScoreResult> scores;
  SceneSpec s = scene;
  std::uint64_t injected_before = 0;
  while (!schedule.done()) {
    const RunResult r = run_scene(s, options);
    scores.push_back(r.score);
    out.simulated_s += r.simulated_s;
    std::uint64_t injected = 0;
    for (const CanFaultKindResult& k : schedule.result().kind) injected += k.injected;
    if (injected == injected_before && !schedule.done()) {
      throw std::runtime_error(scene.file + ": a run of " + std::to_string(r.cycles) +
                               " cycles completed no injection; the scene is too short for a fault campaign");
    }
    injected_before = injected;
    ++s.seed;  // the next run: other noise, model error and gateway choices
  }
  out.campaign = schedule.result();
  out.score = merge_scores(scores);
  return out;
}

}  // namespace tauguard::sim
