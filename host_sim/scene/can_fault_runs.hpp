// A fault-injection campaign longer than one scene (can_link/fault_campaign.hpp): the scene
// runs over the CAN link again and again, each run with the next seed (other sensor noise,
// other model error, another faulty gateway), until every error was injected `per_kind`
// times. The first run uses the scene's own seed.
#pragma once

#include <cstdint>

#include "tauguard/host_sim/can_link/fault_campaign.hpp"
#include "tauguard/host_sim/scene/run_scene.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"

namespace tauguard::sim {

struct CanFaultRuns {
  CanFaultCampaignResult campaign;
  ScoreResult score;  // the runs' scores merged: what the injected faults did to detection
  double simulated_s = 0;
};

// `options`: as for run_scene; bus, can_faults and the seed are set per run. Throws
// std::runtime_error if a run of the scene is too short to complete a single injection.
CanFaultRuns run_can_fault_campaign(const SceneSpec& scene, RunOptions options, int per_kind, std::uint64_t seed);

}  // namespace tauguard::sim
