// A campaign: many randomised collisions on random motion, plus long collision-free motion,
// from one seed; the runs are independent scenes (the base scene's robot, plant, controller
// and detector) spread over the machine's cores, and scored as one. Read from a
// tauguard-campaign-1 YAML file (docs/host-sim.md documents the fields).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tauguard/host_sim/scene/run_scene.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"
#include "tauguard/host_sim/scene/score.hpp"

namespace tauguard::sim {

struct CampaignSpec {
  std::string file;
  std::string name;
  std::string description;
  SceneSpec base;  // from `scene:`, relative to the campaign file
  unsigned long long seed = 1;
  // The model error's seed (one robot); default: seed. Set, it keeps the robot when seed
  // (noise, motion, collisions) changes, so a calibration fitted on one campaign's
  // collision-free runs can be evaluated on another's motion of the same robot.
  std::optional<unsigned long long> robot_seed;
  int runs = 1;                 // runs with collisions (0: a collision-free campaign)
  double run_duration_s = 60;
  int collisions_per_run = 5;
  int collision_free_runs = 0;  // runs without collisions, of run_duration_s each
  // Random motion of every run (a random quintic, thesis Chapters 3 and 4).
  std::vector<int> moving_joints;  // 1-based
  double margin_rad = 0.2, speed_fraction = 0.5, min_segment_s = 1.0;
  // Random collisions: kind, link, direction (uniform on the sphere, in the link frame),
  // point (the link's centre of mass in the nominal description), peak force (log-uniform
  // in [min, max]), length (uniform), start (uniform in the run, at least spacing_s apart).
  std::vector<std::string> kinds = {"ramp", "impulse"};
  std::vector<int> links;  // 1-based
  double peak_min_N = 5, peak_max_N = 100;
  double length_min_s = 0.1, length_max_s = 0.5;
  double first_s = 3;     // no collision before (the observer and filters settle)
  double spacing_s = 4;   // between collision starts
};

CampaignSpec load_campaign(const std::string& path);

// The scenes of the campaign, run by run: each run's collisions and seed; the motion is
// drawn from the same seed (motion_seed) by run_campaign.
struct CampaignRun {
  SceneSpec scene;
  std::uint64_t motion_seed = 0;
};
std::vector<CampaignRun> campaign_runs(const CampaignSpec& campaign);

struct CampaignResult {
  ScoreResult score;  // all runs merged
  std::vector<ScoreResult> runs;
  double simulated_s = 0, wall_s = 0, cpu_s = 0;
  int jobs = 1;
  std::uint32_t faults_seen = 0;
};

// jobs <= 0: one per hardware thread. progress: called after each finished run.
// free_run_log_dir: when not empty, each collision-free run writes its tauguard-log-1 CSV
// there as <run name>.csv (the runs with collisions are not logged: their logs would not
// be collision-free training data).
CampaignResult run_campaign(const CampaignSpec& campaign, const RunOptions& options, int jobs,
                            const std::function<void(int done, int total, double simulated_s, double wall_s)>& progress,
                            const std::string& free_run_log_dir = "");
// Run k (1-based, in the order of campaign_runs: the runs with collisions first) alone, with
// the motion, collisions and seeds it has in the whole campaign, so that one collision of a
// campaign can be looked at with its trace and plots. Its score is the one run_campaign
// gives that run. Throws SceneError naming the range when k is not a run of the campaign.
RunResult run_campaign_run(const CampaignSpec& campaign, int k, const RunOptions& options);

// The log file of a collision-free run under free_run_log_dir.
std::string free_run_log_path(const std::string& dir, const CampaignRun& run);

// Campaign files begin with `format: tauguard-campaign-1`.
bool is_campaign_file(const std::string& path);

}  // namespace tauguard::sim
