#include "tauguard/host_sim/scene/campaign.hpp"

#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <thread>

#include "tauguard/formats/trajectory/random_quintic.hpp"
#include "tauguard/formats/common/text.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/host_sim/scene/yaml_file.hpp"

namespace tauguard::sim {
namespace {

using formats::Field;

using yaml_file::positive;

int whole(const Field& f, int min) {
  const double v = f.number();
  if (v != std::floor(v) || v < min) f.fail("must be a whole number >= " + std::to_string(min) + ", got " + f.text());
  return static_cast<int>(v);
}

std::pair<double, double> range(const Field& f) {
  const auto v = f.numbers(2);
  if (!(v[0] > 0 && v[1] >= v[0])) f.fail("expected [min, max] with 0 < min <= max");
  return {v[0], v[1]};
}

CampaignSpec parse(const YAML::Node& doc, const std::string& path) {
  const Field root(doc, "", &path, formats::raise_as<SceneError>);
  root.only_keys({"format", "name", "description", "scene", "seed", "robot_seed", "runs", "run_duration_s", "collisions_per_run",
                  "collision_free_runs", "motion", "collisions"});
  if (root["format"].text() != "tauguard-campaign-1") {
    root["format"].fail("expected 'tauguard-campaign-1', got '" + root["format"].text() + "'");
  }
  CampaignSpec c;
  c.file = path;
  c.name = root["name"].text();
  if (root.has("description")) c.description = root["description"].text();
  const std::string scene = (std::filesystem::path(path).parent_path() / root["scene"].text()).lexically_normal().string();
  try {
    c.base = load_scene(scene);
  } catch (const SceneError& e) {
    root["scene"].fail(std::string("the base scene does not load: ") + e.what());
  }
  if (root.has("seed")) c.seed = static_cast<unsigned long long>(whole(root["seed"], 0));
  if (root.has("robot_seed")) c.robot_seed = static_cast<unsigned long long>(whole(root["robot_seed"], 0));
  c.runs = whole(root["runs"], 0);
  c.run_duration_s = positive(root["run_duration_s"]);
  c.collisions_per_run = whole(root["collisions_per_run"], 0);
  if (root.has("collision_free_runs")) c.collision_free_runs = whole(root["collision_free_runs"], 0);
  if (c.runs + c.collision_free_runs == 0) root["runs"].fail("runs and collision_free_runs are both 0: nothing to run");

  const Field m = root["motion"];
  m.only_keys({"joints", "margin_deg", "speed_fraction", "min_segment_s"});
  for (std::size_t i = 0; i < m["joints"].size(); ++i) c.moving_joints.push_back(whole(m["joints"].at(i), 1));
  if (c.moving_joints.empty()) m["joints"].fail("no joints to move");
  if (m.has("margin_deg")) c.margin_rad = m["margin_deg"].number() * M_PI / 180.0;
  if (m.has("speed_fraction")) c.speed_fraction = positive(m["speed_fraction"]);
  if (m.has("min_segment_s")) c.min_segment_s = positive(m["min_segment_s"]);

  const Field k = root["collisions"];
  k.only_keys({"kinds", "links", "peak_N", "length_s", "first_s", "spacing_s"});
  if (k.has("kinds")) {
    c.kinds.clear();
    for (std::size_t i = 0; i < k["kinds"].size(); ++i) {
      const std::string kind = k["kinds"].at(i).text();
      if (kind != "ramp" && kind != "impulse") k["kinds"].at(i).fail("campaign collisions are ramp or impulse, got '" + kind + "'");
      c.kinds.push_back(kind);
    }
    if (c.kinds.empty()) k["kinds"].fail("no kinds");
  }
  for (std::size_t i = 0; i < k["links"].size(); ++i) {
    c.links.push_back(whole(k["links"].at(i), 1));  // checked against the robot by campaign_runs
  }
  if (c.links.empty()) k["links"].fail("no links");
  std::tie(c.peak_min_N, c.peak_max_N) = range(k["peak_N"]);
  std::tie(c.length_min_s, c.length_max_s) = range(k["length_s"]);
  if (k.has("first_s")) c.first_s = positive(k["first_s"]);
  if (k.has("spacing_s")) c.spacing_s = positive(k["spacing_s"]);
  if (c.collisions_per_run > 0) {
    const double slot = (c.run_duration_s - c.first_s) / c.collisions_per_run;
    if (slot < c.spacing_s || slot < c.length_max_s + c.base.grace_s) {
      root["collisions_per_run"].fail(std::to_string(c.collisions_per_run) + " collisions in " +
                                      format_number(c.run_duration_s) + " s leave " + format_number(slot) +
                                      " s each, less than spacing_s or the longest collision plus the grace time");
    }
  }
  return c;
}

}  // namespace

CampaignSpec load_campaign(const std::string& path) { return yaml_file::parse(path, "campaign file", parse); }

bool is_campaign_file(const std::string& path) {
  try {
    const YAML::Node doc = YAML::LoadFile(path);
    return doc.IsMap() && doc["format"] && doc["format"].IsScalar() && doc["format"].Scalar() == "tauguard-campaign-1";
  } catch (const YAML::Exception&) {
    return false;
  }
}

std::vector<CampaignRun> campaign_runs(const CampaignSpec& c) {
  const robot::RobotDescription nominal = robot::load(c.base.robot_file);
  for (int link : c.links) {
    if (link > nominal.dof()) {
      throw SceneError(c.file + ": collisions.links: link " + std::to_string(link) + " outside 1.." +
                       std::to_string(nominal.dof()));
    }
  }
  for (int j : c.moving_joints) {
    if (j > nominal.dof()) {
      throw SceneError(c.file + ": motion.joints: joint " + std::to_string(j) + " outside 1.." + std::to_string(nominal.dof()));
    }
  }
  std::vector<CampaignRun> runs;
  const int total = c.runs + c.collision_free_runs;
  for (int i = 0; i < total; ++i) {
    CampaignRun run;
    run.scene = c.base;
    run.scene.name = c.name + "-run" + std::to_string(i + 1);
    run.scene.duration_s = c.run_duration_s;
    run.scene.seed = c.seed * 100003ull + static_cast<unsigned long long>(i);  // noise per run
    run.scene.model_seed = c.robot_seed.value_or(c.seed);  // one robot: the same model error in every run
    run.motion_seed = c.seed * 7919ull + static_cast<unsigned long long>(i);
    run.scene.collisions.clear();
    if (i < c.runs) {
      std::mt19937_64 rng(c.seed * 0x9e3779b97f4a7c15ull + static_cast<unsigned long long>(i) + 1);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      std::normal_distribution<double> n(0.0, 1.0);
      const double slot = (c.run_duration_s - c.first_s) / c.collisions_per_run;
      for (int k = 0; k < c.collisions_per_run; ++k) {
        CollisionSpec s;
        s.kind = c.kinds[static_cast<std::size_t>(u(rng) * static_cast<double>(c.kinds.size())) % c.kinds.size()];
        s.link = c.links[static_cast<std::size_t>(u(rng) * static_cast<double>(c.links.size())) % c.links.size()];
        const Eigen::Vector3d com = nominal.links[static_cast<std::size_t>(s.link - 1)].com;
        s.point_m = {com.x(), com.y(), com.z()};
        Eigen::Vector3d d(n(rng), n(rng), n(rng));
        if (d.norm() < 1e-9) d = Eigen::Vector3d::UnitX();
        d.normalize();
        s.direction = {d.x(), d.y(), d.z()};
        s.peak_N = c.peak_min_N * std::pow(c.peak_max_N / c.peak_min_N, u(rng));
        const double length = c.length_min_s + (c.length_max_s - c.length_min_s) * u(rng);
        const double room = std::max(0.0, slot - length - c.base.grace_s);
        s.start_s = c.first_s + k * slot + room * u(rng);
        if (s.kind == "ramp") {
          s.rise_s = s.fall_s = length / 4;
          s.hold_s = length / 2;
        } else {
          s.duration_s = length;
        }
        run.scene.collisions.push_back(s);
      }
    }
    runs.push_back(run);
  }
  return runs;
}

std::string free_run_log_path(const std::string& dir, const CampaignRun& run) {
  return (std::filesystem::path(dir) / (run.scene.name + ".csv")).string();
}

namespace {

// One run: its random motion drawn from the run's motion seed, then the scene.
RunResult run_one(const CampaignSpec& c, const CampaignRun& run, const std::vector<robot::JointLimits>& limits,
                  RunOptions o) {
  RandomQuinticOptions m;
  m.seed = run.motion_seed;
  m.duration = c.run_duration_s;
  for (int j : c.moving_joints) m.moving_joints.push_back(j - 1);
  m.margin = c.margin_rad;
  m.speed_fraction = c.speed_fraction;
  m.min_segment = c.min_segment_s;
  const RandomQuinticTrajectory motion(limits, m);
  o.trajectory = &motion;
  return run_scene(run.scene, o);
}

}  // namespace

RunResult run_campaign_run(const CampaignSpec& c, int k, const RunOptions& options) {
  const std::vector<CampaignRun> runs = campaign_runs(c);
  if (k < 1 || k > static_cast<int>(runs.size())) {
    throw SceneError(c.file + ": no run " + std::to_string(k) + ": the campaign has runs 1.." + std::to_string(runs.size()) +
                     " (" + std::to_string(c.runs) + " with collisions, then " + std::to_string(c.collision_free_runs) +
                     " collision-free)");
  }
  const robot::RobotDescription nominal = robot::load(c.base.robot_file);
  return run_one(c, runs[static_cast<std::size_t>(k - 1)], joint_limits(nominal), options);
}

CampaignResult run_campaign(const CampaignSpec& c, const RunOptions& options, int jobs,
                            const std::function<void(int, int, double, double)>& progress,
                            const std::string& free_run_log_dir) {
  const std::vector<CampaignRun> runs = campaign_runs(c);
  const robot::RobotDescription nominal = robot::load(c.base.robot_file);
  const std::vector<robot::JointLimits> limits = joint_limits(nominal);
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs = std::min<int>(jobs, static_cast<int>(runs.size()));

  CampaignResult out;
  out.jobs = jobs;
  out.runs.resize(runs.size());
  std::vector<std::uint32_t> faults(runs.size(), 0);
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex mu;
  std::exception_ptr failure;
  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  double simulated = 0;
  const auto worker = [&] {
    for (;;) {
      const std::size_t i = next++;
      if (i >= runs.size()) return;
      try {
        RunOptions o = options;
        o.progress = false;
        o.record_trace = false;
        o.log_file.clear();
        if (!free_run_log_dir.empty() && runs[i].scene.collisions.empty()) o.log_file = free_run_log_path(free_run_log_dir, runs[i]);
        const RunResult r = run_one(c, runs[i], limits, o);
        std::lock_guard<std::mutex> lock(mu);
        out.runs[i] = r.score;
        faults[i] = r.faults_seen;
        simulated += r.simulated_s;
        const int d = ++done;
        if (progress) {
          progress(d, static_cast<int>(runs.size()), simulated,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!failure) failure = std::current_exception();
        next = runs.size();  // stop the other workers
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < jobs; ++w) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  out.score = merge_scores(out.runs);
  for (std::uint32_t f : faults) out.faults_seen |= f;
  out.simulated_s = simulated;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  out.cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return out;
}

}  // namespace tauguard::sim
