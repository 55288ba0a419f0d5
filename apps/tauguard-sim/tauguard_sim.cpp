// tauguard-sim: runs a scene (host_sim/scenes/*.yaml) through the simulated robot and the
// firmware detector, and writes its results table (Markdown, CSV) and plots (PNG).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>
#include <string>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/host_sim/scene/campaign.hpp"
#include "tauguard/host_sim/scene/can_fault_runs.hpp"
#include "tauguard/host_sim/scene/html_report.hpp"
#include "tauguard/host_sim/scene/plots.hpp"
#include "tauguard/host_sim/scene/report.hpp"
#include "tauguard/host_sim/scene/run_scene.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"
#include "tauguard/host_sim/scene/sensitivity.hpp"
#include "tauguard/formats/calibration/calibration.hpp"

namespace {

constexpr const char* kUsage = R"(Usage: tauguard-sim SCENE.yaml [options]
       tauguard-sim CAMPAIGN.yaml [options]

Runs a tauguard-scene-1 scene (host_sim/scenes/) end to end: the simulated robot (its own
rigid-body dynamics, friction, sensors) under its controller follows the scene's trajectory,
the scene's collisions push on it, and the firmware detector (fixed point unless --double)
watches the sensor data at the control rate. Every threshold family is scored against the
true contacts: detections, misses, false alarms, delays and the isolated link.
A tauguard-campaign-1 file instead runs many randomised collisions on random motion, plus
collision-free runs, as independent scenes spread over the cores, scored as one.

Options:
  --out DIR         where the results go (default: sim-results/<scene name>)
  --seed N          override the scene's seed (sensor noise, random motion, and the model
                    error unless the scene or campaign fixes it with robot_seed)
  --duration S      simulate S seconds instead of the scene's duration
  --reaction R      none, stop or gravity: what the controller does after a detection
  --double          run the detector's double-precision twin instead of the fixed point
  --calibration F   apply this tauguard-calibration-1 file (from tauguard-calibrate) after the
                    robot's defaults, instead of the scene's detector.calibration
  --detector-model M  the generated model the detector runs (one of the shipped robots, e.g.
                    lwr4_identified), instead of the scene's detector.model or its robot
                    file's; the plant is still the scene's robot
  --log FILE        scenes: write what the detector's Input receives every cycle (t, q,
                    tau_m, tau_s) to FILE as a tauguard-log-1 CSV, for tauguard-calibrate;
                    campaigns: FILE is a directory, and each collision-free run writes
                    FILE/<campaign>-run<k>.csv (runs with collisions are not logged)
  --bus B           direct (default) or can: the sensor data reaches the detector through
                    emulated joint modules on the in-process CAN bus (docs/can-protocol.md),
                    in the protocol's formats, and the controller's reaction follows the
                    modules' stop broadcast
  --can-faults N    scenes: inject each of the eight IEC 61784-3 communication errors N
                    times at random cycles into the CAN traffic (implies --bus can; the
                    reaction is off and the detector is reset after each), rerunning the
                    scene with the next seed until all are in; checks every cycle, prints
                    the counts, writes DIR/<scene>_can_faults.txt; exit 1 if a check failed
  --fault-seed S    the injections' random times and order (default 1)
  --no-plots        do not draw the PNGs (gnuplot is then not needed)
  --quiet           no progress or stage lines and no tables, only the file list
  --jobs N          campaigns: runs in parallel (default: one per hardware thread)
  --run K           campaigns: run only run K (1-based: the runs with collisions first, then
                    the collision-free ones) with the motion, collisions and seeds it has in
                    the whole campaign, and report it as a scene: its tables, trace and
                    plots under the name <campaign>-run<K> (a collision's row in the
                    campaign's events table is in run ceil(collision / collisions_per_run));
                    --log FILE then logs that run
  --sensitivity     campaigns: also the sensitivity table (docs/results/sensitivity.md): per family
                    the detection rate and median delay per bin of true peak joint torque,
                    and T95, the smallest peak joint torque T such that at least 95 % of the
                    collisions at or above T are detected (over at least --min-tail of them),
                    counted only when the family raised no false alarm in the
                    campaign's collision-free runs (all runs if it has none); writes
                    DIR/<campaign>_sensitivity.md and .csv and prints the table
  --bins E1,E2,...  the bin edges in N m, increasing (default 1,2,4,8,16,30)
  --min-tail N      collisions at or above a torque needed before it can be T95 (default 20)
  --rate F          the detection rate of the threshold torque instead of 0.95 (e.g. 0.8
                    for T80: a comparison of families that never reach 95 %)
  --help            this text

Writes DIR/index.html (the page to open first: tables, plots, calibration, links),
DIR/<scene>_results.md, <scene>_summary.csv (one row per family), <scene>_events.csv (one
row per collision and family), and <scene>_<family>.png with <scene>_trace.dat and
<scene>_plots.gp (rerun: gnuplot <scene>_plots.gp; SVG: gnuplot -e "format='svg'" ...);
with a scene's published results (its reference block) <scene>_reference.md, and with a
calibration its copy <scene>_calibration.yaml. Prints the results table, the comparison
with the reference, the files, and the simulation speed (simulated s per wall s). A
campaign writes the same three tables (no plots, no page) under the campaign's name.
Progress and stage lines (simulate, plot, report) go to stderr, not with --quiet.
toolchain/sensitivity-lwr.sh runs the issue 6 study end to end (collision-free logs,
tauguard-calibrate, the campaign with the calibration and --sensitivity).
Exit status: 0 done, 1 a run-time failure, 2 a bad command line or scene file.
)";

// The exit status of a command's body: a bad scene is 2, any other failure 1.
template <class Body>
int with_exit_status(Body&& body) {
  try {
    return body();
  } catch (const tauguard::sim::SceneError& e) {
    std::fprintf(stderr, "tauguard-sim: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-sim: %s\n", e.what());
    return 1;
  }
}

int usage_error(const std::string& what) { return tauguard::apps::usage_error("tauguard-sim", what); }

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  return static_cast<bool>(f);
}

// The three tables of a scored run into out_dir, named after it; returns their paths.
std::vector<std::string> write_tables(const std::string& out_dir, const tauguard::sim::ReportHeader& header,
                                      const tauguard::sim::ScoreResult& score, const std::string& markdown) {
  using namespace tauguard::sim;
  const std::string base = out_dir + "/" + header.scene;
  std::vector<std::string> files = {base + "_results.md", base + "_summary.csv", base + "_events.csv"};
  if (!write_file(files[0], markdown) || !write_file(files[1], summary_csv(score)) ||
      !write_file(files[2], events_csv(score))) {
    throw std::runtime_error("cannot write the results into " + out_dir);
  }
  return files;
}

// A stage line on stderr (not with --quiet), so that no stage of a run is silent.
void stage(bool quiet, const std::string& what) {
  if (quiet) return;
  std::fflush(stdout);  // in order with the tables when both go to one log
  std::fprintf(stderr, "tauguard-sim: %s\n", what.c_str());
}

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// A scene's run (or one run of a campaign, --run): its tables, plots, the comparison with
// the scene's published results, the page (index.html) and the summary lines.
int report_scene_run(const tauguard::sim::SceneSpec& scene, tauguard::sim::RunResult run, const std::string& out_dir,
                     const tauguard::sim::RunOptions& opt, bool plots, bool quiet) {
  using namespace tauguard::sim;
  const ReportHeader header{scene.name, scene.file, run.robot, scene.seed, opt.fixed_point ? "fixed" : "double",
                            scene.tool ? scene.tool->mass : 0.0};
  const std::string md = results_markdown(header, run.score);
  std::vector<std::string> files = write_tables(out_dir, header, run.score, md);
  std::optional<ReferenceComparison> reference;
  if (scene.reference) {
    reference = compare_with_reference(*scene.reference, run.score);
    files.push_back(out_dir + "/" + scene.name + "_reference.md");
    if (!write_file(files.back(), "# " + scene.name + " beside " + scene.reference->source + "\n\n" + reference->markdown +
                                      "\n" + reference->differences + "\n")) {
      throw std::runtime_error("cannot write " + files.back());
    }
  }
  // The applied calibration, copied beside the results so that the directory says what ran.
  HtmlReportInput page;
  if (!scene.calibration_file.empty()) {
    page.calibration_from = scene.calibration_file;
    page.calibration_text = read_text(scene.calibration_file);
    page.calibration = tauguard::calibration::load_calibration(scene.calibration_file);
    page.calibration_file = scene.name + "_calibration.yaml";
    files.push_back(out_dir + "/" + page.calibration_file);
    if (!write_file(files.back(), page.calibration_text)) throw std::runtime_error("cannot write " + files.back());
  }
  std::vector<std::string> pngs;
  if (plots) {
    run.plot.out_dir = out_dir;
    run.plot.scene = scene.name;
    stage(quiet, "plot: " + scene.name + " (gnuplot, one PNG per enabled family)");
    pngs = write_plots(run.plot, run.trace, run.score);
    files.push_back(out_dir + "/" + scene.name + "_trace.dat");
    files.push_back(out_dir + "/" + scene.name + "_plots.gp");
    for (const auto& png : pngs) files.push_back(png);
  }
  char run_line[200];
  std::snprintf(run_line, sizeof run_line, "%.1f s simulated in %.2f s wall: %.1f times real time (%llu cycles%s)",
                run.simulated_s, run.wall_s, run.wall_s > 0 ? run.simulated_s / run.wall_s : 0.0,
                static_cast<unsigned long long>(run.cycles), opt.fixed_point ? ", fixed-point detector" : ", double detector");

  stage(quiet, "report: " + out_dir + "/index.html");
  page.header = header;
  page.description = scene.description;
  page.results_markdown = md;
  page.reference = reference;
  if (scene.reference) page.reference_source = scene.reference->source;
  for (const auto& png : pngs) page.images.push_back(file_name(png));
  for (const auto& f : files) page.files.push_back(file_name(f));
  page.run_line = run_line;
  const std::string index = out_dir + "/index.html";
  if (!write_file(index, html_report(page))) throw std::runtime_error("cannot write " + index);
  files.insert(files.begin(), index);

  if (!quiet) std::fputs(md.c_str(), stdout);
  if (reference) std::printf("\n%s%s\n", quiet ? "" : (reference->markdown + "\n").c_str(), reference->differences.c_str());
  std::printf("\n%s: %s\n", scene.name.c_str(), run_line);
  if (run.faults_seen != 0) {
    std::printf("detector faults seen: bits 0x%02x in %llu cycles (docs/detector.md lists the codes)\n",
                run.faults_seen, static_cast<unsigned long long>(run.fault_cycles));
  }
  if (opt.bus == SensorBus::kCan) {
    std::printf("over the CAN bus: %llu joint frames, %llu cycles with a receiver fault code\n",
                static_cast<unsigned long long>(run.can_frames), static_cast<unsigned long long>(run.can_fault_cycles));
  }
  if (run.reacted) std::printf("reaction '%s' at %.3f s\n", (opt.reaction.empty() ? scene.reaction : opt.reaction).c_str(), run.reaction_time_s);
  std::printf("peak contact force: %.1f N\n", run.peak_contact_force_N);
  std::printf("results:\n");
  for (const auto& f : files) std::printf("  %s\n", f.c_str());
  if (!opt.log_file.empty()) std::printf("log: %s\n", opt.log_file.c_str());
  return 0;
}

int run_campaign_command(const std::string& path, std::string out_dir, tauguard::sim::RunOptions opt,
                         std::optional<unsigned long long> seed, int jobs, bool quiet, const std::string& calibration,
                         const std::string& detector_model,
                         const std::optional<tauguard::sim::SensitivityOptions>& sensitivity, int run_k, bool plots) {
  using namespace tauguard::sim;
  CampaignSpec campaign;
  try {
    campaign = load_campaign(path);
    if (seed) campaign.seed = *seed;
    if (!calibration.empty()) campaign.base.calibration_file = calibration;
    if (!detector_model.empty()) campaign.base.robot = detector_model;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-sim: %s\n", e.what());
    return 2;
  }
  if (out_dir.empty()) out_dir = "sim-results/" + campaign.name;
  if (run_k > 0) {
    // One run as a scene: its trace and plots, and --log writes its own log file.
    return with_exit_status([&] {
      const std::vector<CampaignRun> runs = campaign_runs(campaign);
      RunResult run = run_campaign_run(campaign, run_k, opt);
      std::filesystem::create_directories(out_dir);
      return report_scene_run(runs[static_cast<std::size_t>(run_k - 1)].scene, std::move(run), out_dir, opt, plots, quiet);
    });
  }
  return with_exit_status([&] {
    std::filesystem::create_directories(out_dir);
    const std::string log_dir = opt.log_file;
    opt.log_file.clear();
    if (!log_dir.empty()) std::filesystem::create_directories(log_dir);
    // About ten progress lines however many runs (every run when there are few).
    const auto progress = [&](int done, int total, double simulated, double wall) {
      if (quiet) return;
      const int every = std::max(1, total / 10);
      if (done % every != 0 && done != total) return;
      std::fprintf(stderr, "  %s: run %d of %d done, %.0f s simulated in %.1f s wall (%.1fx real time)\n",
                   campaign.name.c_str(), done, total, simulated, wall, wall > 0 ? simulated / wall : 0.0);
    };
    const CampaignResult r = run_campaign(campaign, opt, jobs, progress, log_dir);
    const ReportHeader header{campaign.name, campaign.file, campaign.base.robot, campaign.seed,
                              opt.fixed_point ? "fixed" : "double", campaign.base.tool ? campaign.base.tool->mass : 0.0};
    const std::string md = results_markdown(header, r.score);
    std::vector<std::string> files = write_tables(out_dir, header, r.score, md);
    if (!quiet) std::fputs(md.c_str(), stdout);
    if (sensitivity) {
      // The zero-false-alarm rule is judged on the collision-free runs (the issue's hour).
      std::vector<ScoreResult> free_runs;
      for (const ScoreResult& run : r.runs) {
        if (run.events.empty()) free_runs.push_back(run);
      }
      const ScoreResult free = merge_scores(free_runs);
      const SensitivityResult sr = analyse_sensitivity(r.score, *sensitivity, free_runs.empty() ? nullptr : &free);
      const std::string smd = sensitivity_markdown(header, sr);
      files.push_back(out_dir + "/" + campaign.name + "_sensitivity.md");
      files.push_back(out_dir + "/" + campaign.name + "_sensitivity.csv");
      if (!write_file(files[files.size() - 2], smd) || !write_file(files.back(), sensitivity_csv(sr))) {
        throw std::runtime_error("cannot write the sensitivity tables into " + out_dir);
      }
      std::printf("\n%s", smd.c_str());
    }
    if (!log_dir.empty()) {
      int logged = 0;
      for (const CampaignRun& run : campaign_runs(campaign)) logged += run.scene.collisions.empty() ? 1 : 0;
      std::printf("\nlogs: %d collision-free runs in %s\n", logged, log_dir.c_str());
    }
    std::printf("\n%s: %zu runs, %.1f s simulated in %.2f s wall on %d threads: %.1f times real time "
                "(%.1f per CPU second)\n",
                campaign.name.c_str(), r.runs.size(), r.simulated_s, r.wall_s, r.jobs,
                r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0, r.cpu_s > 0 ? r.simulated_s / r.cpu_s : 0.0);
    if (r.faults_seen != 0) std::printf("detector faults seen: bits 0x%02x (docs/detector.md lists the codes)\n", r.faults_seen);
    std::printf("results:\n");
    for (const auto& f : files) std::printf("  %s\n", f.c_str());
    return 0;
  });
}

// --can-faults: the fault-injection campaign in the running scene (scene/can_fault_runs.hpp).
int run_can_faults_command(const tauguard::sim::SceneSpec& scene, const std::string& out_dir,
                           tauguard::sim::RunOptions opt, int per_kind, unsigned long long fault_seed, bool quiet) {
  using namespace tauguard::sim;
  return with_exit_status([&] {
    std::filesystem::create_directories(out_dir);
    opt.record_trace = false;  // many runs: the tables, no plots
    opt.progress = false;
    const CanFaultRuns r = run_can_fault_campaign(scene, opt, per_kind, fault_seed);
    const ReportHeader header{scene.name, scene.file, scene.robot, scene.seed, opt.fixed_point ? "fixed" : "double",
                              scene.tool ? scene.tool->mass : 0.0};
    const std::string md = results_markdown(header, r.score);
    std::vector<std::string> files = write_tables(out_dir, header, r.score, md);
    const std::string table = format_can_fault_campaign(r.campaign);
    const bool ok = r.campaign.all_passed();
    const std::string verdict = ok ? "PASS: every injected error detected and stopped in the promised cycle, no "
                                     "corrupted payload reached the observer\n"
                                   : "FAIL: see the counts above\n";
    files.push_back(out_dir + "/" + scene.name + "_can_faults.txt");
    if (!write_file(files.back(), table + verdict)) throw std::runtime_error("cannot write " + files.back());
    if (!quiet) std::fputs(md.c_str(), stdout);
    std::printf("\n%s: CAN fault injection, %d per error, fault seed %llu, %.1f s simulated\n%s%s",
                scene.name.c_str(), per_kind, fault_seed, r.simulated_s, table.c_str(), verdict.c_str());
    std::printf("results:\n");
    for (const auto& f : files) std::printf("  %s\n", f.c_str());
    return ok ? 0 : 1;
  });
}

// The command line as given; the checks that need to know whether the file is a scene or a
// campaign come after parsing.
struct SimOptions {
  std::vector<std::string> scene_paths;  // one expected; more are refused naming two of them
  std::string out_dir, calibration, detector_model;
  tauguard::sim::RunOptions run;
  bool plots = true, quiet = false;
  int jobs = 0;
  int can_faults = 0;
  int run_k = 0;  // --run: one run of a campaign
  unsigned long long fault_seed = 1;
  std::optional<unsigned long long> seed;
  bool sensitivity = false, sensitivity_options_given = false;
  tauguard::sim::SensitivityOptions sensitivity_options;
};

// The whole of `text` as a number (std::stod's syntax); false if it is not one.
bool read_double(const std::string& text, double& value) {
  std::size_t used = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used != 0 && used == text.size();
}

// --bins E1,E2,...: the sensitivity table's bin edges, each item a number.
std::vector<double> bin_edges(const std::string& text) {
  std::vector<double> edges;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    double e = 0;
    if (!read_double(item, e)) throw tauguard::apps::UsageError("--bins: not a number: '" + item + "' in '" + text + "'");
    edges.push_back(e);
    at = comma + 1;
  }
  return edges;
}

// --rate F: a detection rate in (0, 1].
double detection_rate(const std::string& text) {
  double rate = 0;
  if (!read_double(text, rate) || !(rate > 0 && rate <= 1)) {
    throw tauguard::apps::UsageError("--rate: not a number in (0, 1]: '" + text + "'");
  }
  return rate;
}

// A whole-number option in [min, max], into `to`.
template <class T>
void add_whole_number(CLI::App& app, const std::string& option, T& to, unsigned long long min, unsigned long long max) {
  app.add_option_function<std::string>(option, [&to, option, min, max](const std::string& v) {
    to = static_cast<T>(tauguard::apps::whole_number(option, v, min, max));
  });
}

// The options of a run (a scene, or each run of a campaign).
void add_run_options(CLI::App& app, SimOptions& o) {
  using namespace tauguard::sim;
  namespace apps = tauguard::apps;
  app.add_option("--out", o.out_dir);
  app.add_option_function<std::string>("--seed", [&](const std::string& v) { o.seed = apps::whole_number("--seed", v, 0, ~0ull); });
  app.add_option_function<std::string>("--duration", [&](const std::string& v) { o.run.duration_s = apps::positive_number("--duration", v); });
  app.add_option_function<std::string>("--reaction", [&](const std::string& v) {
    if (v != "none" && v != "stop" && v != "gravity") throw apps::UsageError("--reaction must be none, stop or gravity, got '" + v + "'");
    o.run.reaction = v;
  });
  app.add_flag_callback("--double", [&] { o.run.fixed_point = false; });
  app.add_option("--calibration", o.calibration);
  app.add_option_function<std::string>("--detector-model", [&](const std::string& v) {
    if (!is_built_robot(v)) {
      throw apps::UsageError("--detector-model: no detector is built for '" + v + "'; supported: " + supported_robots());
    }
    o.detector_model = v;
  });
  app.add_option("--log", o.run.log_file);
  app.add_option_function<std::string>("--bus", [&](const std::string& v) {
    if (v != "direct" && v != "can") throw apps::UsageError("--bus must be direct or can, got '" + v + "'");
    o.run.bus = v == "can" ? SensorBus::kCan : SensorBus::kDirect;
  });
  add_whole_number(app, "--can-faults", o.can_faults, 1, 1000000);
  add_whole_number(app, "--fault-seed", o.fault_seed, 0, ~0ull);
  app.add_flag_callback("--no-plots", [&] { o.plots = false; });
  app.add_flag("--quiet", o.quiet);
}

// The options of campaigns only: parallel runs, one run alone, the sensitivity table.
void add_campaign_options(CLI::App& app, SimOptions& o) {
  add_whole_number(app, "--jobs", o.jobs, 1, 4096);
  add_whole_number(app, "--run", o.run_k, 1, 1000000);
  app.add_flag("--sensitivity", o.sensitivity);
  app.add_option_function<std::string>("--bins", [&](const std::string& v) {
    o.sensitivity_options.bin_edges_Nm = bin_edges(v);
    check_sensitivity_options(o.sensitivity_options);  // positive and increasing, or std::invalid_argument
  });
  add_whole_number(app, "--min-tail", o.sensitivity_options.min_tail_count, 1, 1000000);
  app.add_option_function<std::string>("--rate", [&](const std::string& v) { o.sensitivity_options.target_rate = detection_rate(v); });
}

// Fills o; false after --help. Throws, with the message to print, for a bad command line.
bool parse_command_line(int argc, char** argv, SimOptions& o) {
  tauguard::apps::CommandLine cli("tauguard-sim");
  CLI::App& app = cli.app();
  app.add_option("scene", o.scene_paths);
  add_run_options(app, o);
  add_campaign_options(app, o);
  if (!cli.parse(argc, argv)) return false;
  o.sensitivity_options_given = app.count("--bins") + app.count("--min-tail") + app.count("--rate") > 0;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tauguard::sim;
  SimOptions o;
  try {
    if (!parse_command_line(argc, argv, o)) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  } catch (const std::exception& e) {
    return usage_error(e.what());
  }
  if (o.scene_paths.empty()) return usage_error("no scene file given");
  if (o.scene_paths.size() > 1) {
    return usage_error("more than one scene file: '" + o.scene_paths[0] + "' and '" + o.scene_paths[1] + "'");
  }
  const std::string& scene_path = o.scene_paths[0];
  RunOptions& opt = o.run;
  opt.progress = !o.quiet;
  opt.record_trace = o.plots;

  if (o.sensitivity_options_given && !o.sensitivity) return usage_error("--bins, --min-tail and --rate need --sensitivity");
  if (is_campaign_file(scene_path)) {
    if (o.can_faults > 0) return usage_error("--can-faults is for scenes, not campaign files");
    std::optional<SensitivityOptions> sens;
    if (o.sensitivity) sens = o.sensitivity_options;
    if (o.run_k > 0 && o.sensitivity) {
      return usage_error("--run and --sensitivity: the sensitivity table needs the whole campaign");
    }
    return run_campaign_command(scene_path, o.out_dir, opt, o.seed, o.jobs, o.quiet, o.calibration, o.detector_model, sens,
                                o.run_k, o.plots);
  }
  if (o.sensitivity) return usage_error("--sensitivity is for campaign files: '" + scene_path + "' is a scene");
  if (o.run_k > 0) return usage_error("--run is for campaign files: '" + scene_path + "' is a scene");

  SceneSpec scene;
  try {
    scene = load_scene(scene_path);
    if (o.seed) scene.seed = *o.seed;
    if (!o.calibration.empty()) scene.calibration_file = o.calibration;
    if (!o.detector_model.empty()) scene.robot = o.detector_model;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-sim: %s\n", e.what());
    return 2;
  }
  std::string out_dir = o.out_dir.empty() ? "sim-results/" + scene.name : o.out_dir;
  if (o.can_faults > 0) {
    if (!opt.log_file.empty()) return usage_error("--log and --can-faults: the runs would share one log");
    return run_can_faults_command(scene, out_dir, opt, o.can_faults, o.fault_seed, o.quiet);
  }
  return with_exit_status([&] {
    std::filesystem::create_directories(out_dir);
    stage(o.quiet, "simulate and score: " + scene.name + " (" + std::to_string(scene.collisions.size()) + " collisions, " +
                       (opt.fixed_point ? "fixed-point" : "double") + " detector" +
                       (scene.calibration_file.empty() ? "" : ", calibration " + scene.calibration_file) + ")");
    return report_scene_run(scene, run_scene(scene, opt), out_dir, opt, o.plots, o.quiet);
  });
}
