// tauguard-calibrate: fits the detector's constant, time-variant and velocity-based
// thresholds to collision-free logs (thesis eq. 5.32, 5.33, 5.39, 4.45, 4.46, 4.21;
// docs/calibration.md), checks the
// bands on training and evaluation logs, and writes the calibration file and its C++ header.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/formats/calibration/calibration.hpp"
#include "tauguard/formats/calibration/emit_header.hpp"
#include "tauguard/formats/calibration/sha256.hpp"
#include "tauguard/calibration/fit/fits/fit.hpp"
#include "tauguard/formats/log/log_reader.hpp"
#include "tauguard/calibration/fit/replay/replay.hpp"
#include "tauguard/apps/tauguard-calibrate/report.hpp"

namespace {

using namespace tauguard::calibration;
using tauguard::apps::UsageError;

constexpr const char* kUsage = R"(Usage: tauguard-calibrate --train LOG.csv [LOG.csv ...] [--eval LOG.csv ...] --out CAL.yaml [options]
       tauguard-calibrate --calibration CAL.yaml --emit-header FILE.hpp

Fits the detector's threshold parameters to collision-free tauguard-log-1 logs (written by
tauguard-sim --log, or by the FRI shim): each log is replayed through the firmware
detector's double-precision twin with the robot's defaults, then per joint
  constant      beta = (1 + margin) max |r|  (eq. 5.32; beta_s likewise on r_s with sensors)
  time-variant  gamma and eps_fr (eq. 5.33) or gamma and C (eq. 5.39) by least squares of r
                on h and the lagged friction regressor, alpha the smallest half-width that
                covers the rest, times (1 + margin).
  velocity      gamma and tau_fme(qd) per velocity bin by least squares of r on h and the
                lagged bin indicators (eq. 4.45); with torque sensors also gamma_s and
                tau_sfe(qd) on r_s (eq. 4.46), by default as one problem with gamma = gamma_s
                and the measured sum of eq. 4.21; L(qd), U(qd) the extreme errors per bin,
                widened about their middle by the margin.
  model-based   with --model-based: the band's per-joint constant (eq. 3.36's |tau~_L| +
                |tau~_fr| + B_d, the detector's model_band_constant), the smallest c >= 0
                with which the generated band plus c covers (1 + margin) |tau_c| at every
                training cycle.
The evaluation logs are replayed with the fitted values: the table reports per joint and
family the peak |residual - centre| / half-width on the training and evaluation logs, and
the cycles outside the band (false alarms) on the evaluation logs. The calibration file keeps
these checks (checks:) and the evaluation logs' names and SHA-256 (evaluation:).

Options:
  --train LOG...          training logs (collision-free)
  --eval LOG...           evaluation logs (collision-free), not used by the fit
  --out FILE              the calibration file to write (tauguard-calibration-1 YAML)
  --emit-header FILE      also write the C++ header (constexpr apply() for the MCU build)
  --calibration FILE      with --emit-header alone: the header of an existing calibration
  --robot NAME            the logs must be for this robot (default: the first log's)
  --joints LIST           joints to fit, e.g. 1,2,3 (default: all); the others keep defaults
  --families LIST         families to fit, e.g. constant,time_variant (default: all of
                          constant, constant_sensor, time_variant, velocity, velocity_sensor
                          and, with --model-based, model_based); the others keep defaults
  --margin F              fraction added to the covering beta and alpha (default 0.1)
  --family-margin FAM=F   this family's margin instead (repeatable; FAM: constant,
                          constant_sensor, time_variant, velocity, velocity_sensor,
                          model_based); the
                          file's margin stays --margin and its notes list these
  --choose-margins LIST   e.g. 0.1,0.25,0.5,1,2: for each family the smallest of these
                          margins at which the --eval logs (collision-free, not used by
                          the fit) have no cycle outside its band on the fitted joints;
                          a family outside at every one takes the last, with a warning.
                          Replaces --margin and --family-margin (needs --eval)
  --model-based           also replay the model-based family (about twice the replay time)
                          and fit its band's per-joint constant
  --tv-variant V          auto, eps_fr or lwr (default auto: eq. 5.39 where the robot's
                          defaults use it on any joint, else eq. 5.33)
  --min-motion RAD        a joint whose angle spans less is held: its friction term keeps
                          the default (default 0.02)
  --held-joints H         fit or defaults (default fit): a held joint's bands on r are
                          fitted like any joint's, or keep the robot's defaults, with a
                          warning (its bands on r_s are fitted either way; docs/calibration.md,
                          "Held joints")
  --min-h-range NM        h spanning less leaves gamma at its default (default 0.01)
  --min-bin-samples N     a velocity bin with fewer training cycles takes the values of the
                          nearest bin that has enough (default 100)
  --velocity-problem P    auto, combined or separate (default auto: combined through eq.
                          4.21 where the logs have torque sensors)
  --period-tolerance F    a log's time step may differ from its period by F of it (default 0.1)
  --min-rows N            fewer rows in a log is an error (default 100)
  --velocity-filter NAME  the detector's velocity filter (default: the log's, else the defaults')
  --observer-gain LIST    K_I per joint (default: the log's, else the defaults')
  --quiet                 no tables or progress lines, only warnings and the files written
  --help                  this text

Exit status: 0 done, 1 a run-time failure, 2 a bad command line, log or calibration file.
)";

bool is_family(const std::string& name) { return tauguard::detector::family_index(name.c_str()) >= 0; }

std::vector<int> joint_list(const std::string& text) {
  std::vector<int> out;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    int j = 0;
    try {
      j = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || j < 1) throw UsageError("--joints: not a joint number >= 1: '" + item + "'");
    out.push_back(j - 1);
  }
  return out;
}

double number(const std::string& text, const char* option) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw UsageError(std::string(option) + ": not a number: '" + text + "'");
  return v;
}

std::vector<double> number_list(const std::string& text, const char* option) {
  std::vector<double> out;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(number(item, option));
  return out;
}

// One of `choices` by name, else the option's message listing them: "--tv-variant must be
// auto, eps_fr or lwr, got 'x'".
template <class T>
T choice(const std::string& option, const std::string& value, const std::vector<std::pair<std::string, T>>& choices) {
  std::string names;
  for (std::size_t k = 0; k < choices.size(); ++k) {
    if (choices[k].first == value) return choices[k].second;
    names += (k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + choices[k].first;
  }
  throw UsageError(option + " must be " + names + ", got '" + value + "'");
}

// A number option, into `to`.
template <class T>
void add_number(CLI::App& app, const std::string& option, T& to) {
  app.add_option_function<std::string>(option, [&to, option](const std::string& v) { to = static_cast<T>(number(v, option.c_str())); });
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  f.close();
  if (!f) throw std::runtime_error("cannot write " + path);
}

struct Args {
  std::vector<std::string> train, eval;
  std::string out, header, calibration, robot;
  FitOptions fit;
  LogReadOptions read;
  ReplayOptions replay;
  bool quiet = false;
  std::vector<double> choose_margins;  // --choose-margins: the ladder, increasing
};

// --families LIST: every item a family's name.
std::set<std::string> family_set(const std::string& text) {
  std::set<std::string> families;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!is_family(item)) {
      throw UsageError("--families: unknown family '" + item + "' in '" + text +
                       "' (constant, constant_sensor, time_variant, velocity, velocity_sensor, model_based)");
    }
    families.insert(item);
  }
  if (families.empty()) throw UsageError("--families needs at least one family");
  return families;
}

// --family-margin FAM=F, into margins.
void add_family_margin(const std::string& text, std::map<std::string, double>& margins) {
  const std::size_t eq = text.find('=');
  const std::string family = text.substr(0, eq);
  if (eq == std::string::npos || !is_family(family)) {
    throw UsageError("--family-margin expects FAMILY=F with FAMILY constant, constant_sensor, time_variant, velocity, "
                     "velocity_sensor or model_based, got '" + text + "'");
  }
  const double m = number(text.substr(eq + 1), "--family-margin");
  if (!(m >= 0)) throw UsageError("--family-margin " + family + " must be >= 0, got '" + text.substr(eq + 1) + "'");
  margins[family] = m;
}

// --choose-margins LIST: increasing margins >= 0.
std::vector<double> margin_ladder(const std::string& text) {
  const std::vector<double> ladder = number_list(text, "--choose-margins");
  for (std::size_t k = 0; k < ladder.size(); ++k) {
    if (!(ladder[k] >= 0) || (k > 0 && !(ladder[k] > ladder[k - 1]))) {
      throw UsageError("--choose-margins must be increasing margins >= 0");
    }
  }
  if (ladder.empty()) throw UsageError("--choose-margins needs at least one margin");
  return ladder;
}

// The files to read and write, and what to fit.
void add_file_and_fit_options(CLI::App& app, Args& a) {
  // Every log after --train or --eval, until the next option; given again, the lists grow.
  app.add_option("--train", a.train)->expected(1, -1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--eval", a.eval)->expected(1, -1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--out", a.out);
  app.add_option("--emit-header", a.header);
  app.add_option("--calibration", a.calibration);
  app.add_option("--robot", a.robot);
  app.add_option_function<std::string>("--joints", [&](const std::string& v) { a.fit.joints = joint_list(v); });
  app.add_option_function<std::string>("--families", [&](const std::string& v) { a.fit.families = family_set(v); });
  app.add_option_function<std::string>("--margin", [&](const std::string& v) {
    a.fit.margin = number(v, "--margin");
    if (!(a.fit.margin >= 0)) throw UsageError("--margin must be >= 0");
  });
  tauguard::apps::repeatable(app.add_option_function<std::vector<std::string>>(
      "--family-margin", [&](const std::vector<std::string>& texts) {
        for (const std::string& text : texts) add_family_margin(text, a.fit.family_margin);
      }));
  app.add_option_function<std::string>("--choose-margins", [&](const std::string& v) { a.choose_margins = margin_ladder(v); });
  app.add_flag("--model-based", a.replay.model_based);
  app.add_flag("--quiet", a.quiet);
}

// The fits' and the replay's settings.
void add_tuning_options(CLI::App& app, Args& a) {
  app.add_option_function<std::string>("--tv-variant", [&](const std::string& v) {
    a.fit.variant = choice<TvVariant>("--tv-variant", v, {{"auto", TvVariant::kAuto}, {"eps_fr", TvVariant::kEpsFr}, {"lwr", TvVariant::kLwr}});
  });
  add_number(app, "--min-motion", a.fit.min_motion_rad);
  app.add_option_function<std::string>("--held-joints", [&](const std::string& v) {
    a.fit.held_joints = choice<HeldJoints>("--held-joints", v, {{"fit", HeldJoints::kFit}, {"defaults", HeldJoints::kDefaultsOnR}});
  });
  add_number(app, "--min-h-range", a.fit.min_h_range_Nm);
  app.add_option_function<std::string>("--min-bin-samples", [&](const std::string& v) {
    const double n = number(v, "--min-bin-samples");
    if (!(n >= 1) || n != static_cast<double>(static_cast<int>(n))) {
      throw UsageError("--min-bin-samples must be a whole number >= 1");
    }
    a.fit.velocity.min_bin_samples = static_cast<int>(n);
  });
  app.add_option_function<std::string>("--velocity-problem", [&](const std::string& v) {
    a.fit.velocity.problem = choice<VelocityProblem>(
        "--velocity-problem", v,
        {{"auto", VelocityProblem::kAuto}, {"combined", VelocityProblem::kCombined}, {"separate", VelocityProblem::kSeparate}});
  });
  add_number(app, "--period-tolerance", a.read.period_tolerance);
  add_number(app, "--min-rows", a.read.min_rows);
  app.add_option("--velocity-filter", a.replay.velocity_filter);
  app.add_option_function<std::string>("--observer-gain", [&](const std::string& v) {
    a.replay.observer_gain = number_list(v, "--observer-gain");
  });
}

// The combinations the options must make.
void check_combinations(const Args& a) {
  if (!a.calibration.empty()) {
    if (a.header.empty() || !a.train.empty()) throw UsageError("--calibration goes with --emit-header alone");
    return;
  }
  if (a.train.empty()) throw UsageError("no training logs (--train)");
  if (a.out.empty()) throw UsageError("no calibration file to write (--out)");
  if (!a.choose_margins.empty() && a.eval.empty()) {
    throw UsageError("--choose-margins needs --eval logs: the margins are chosen on data the fit has not seen");
  }
  if (a.fit.families.count("model_based") && !a.replay.model_based) {
    throw UsageError("--families model_based needs --model-based (the replay of the model-based band)");
  }
  if (!a.choose_margins.empty() && !a.fit.family_margin.empty()) {
    throw UsageError("--choose-margins and --family-margin: choose the margins or give them, not both");
  }
}

// Fills a; false after --help. Throws UsageError for a bad command line.
bool parse(int argc, char** argv, Args& a) {
  tauguard::apps::CommandLine cli("tauguard-calibrate");
  add_file_and_fit_options(cli.app(), a);
  add_tuning_options(cli.app(), a);
  if (!cli.parse(argc, argv)) return false;
  check_combinations(a);
  return true;
}

std::vector<Log> read_logs(const std::vector<std::string>& files, LogReadOptions& options) {
  std::vector<Log> logs;
  for (const auto& f : files) {
    logs.push_back(read_log(f, options));
    if (options.robot.empty()) options.robot = logs.back().header.robot;  // the rest must agree
    if (logs.back().header.control_period_s != logs.front().header.control_period_s) {
      throw LogError(f + ": control period " + std::to_string(logs.back().header.control_period_s) + " s, but " + files.front() +
                     " has " + std::to_string(logs.front().header.control_period_s) + " s");
    }
  }
  return logs;
}

// --choose-margins: for each margin of the ladder, fit with it and replay the evaluation
// logs with that calibration; each family takes the first margin at which no evaluation
// cycle of a fitted joint is outside its band (on collision-free logs every such cycle
// would be a false alarm). The result goes into fit.family_margin.
void choose_margins(const Args& a, FitOptions& fit_options, const std::vector<Series>& training,
                    const std::vector<Log>& eval_logs, const RobotDefaults& defaults, const ReplaySetup& setup) {
  std::map<std::string, double> chosen;
  // The model-based band takes part only when it was replayed (--model-based).
  const auto judged = [&](int b) { return static_cast<Band>(b) != Band::kModelBased || a.replay.model_based; };
  const int judged_bands = a.replay.model_based ? kNumBands : kNumBands - 1;
  if (!a.quiet) std::printf("Margins chosen on the evaluation logs (cycles outside each band, fitted joints):\n");
  for (const double m : a.choose_margins) {
    FitOptions o = fit_options;
    o.margin = m;
    o.family_margin.clear();
    const FitResult f = fit(training, defaults, o);
    const Calibration c = make_calibration(f, defaults, setup.sample_time, setup.observer_gain, m);
    long outside[kNumBands] = {};
    for (const Log& l : eval_logs) {
      const auto checks = check_bands(replay(l, &c, a.replay));
      for (std::size_t j = 0; j < checks.size(); ++j) {
        for (std::size_t b = 0; b < checks[j].size() && b < kNumBands; ++b) {
          if (fits_band(f.joints[j], static_cast<Band>(b))) outside[b] += checks[j][b].outside;
        }
      }
    }
    if (!a.quiet) std::printf("  margin %-6g", m);
    for (int b = 0; b < kNumBands; ++b) {
      if (!judged(b)) continue;
      const std::string name = band_name(static_cast<Band>(b));
      if (!a.quiet) std::printf("  %s %ld", name.c_str(), outside[b]);
      if (outside[b] == 0 && chosen.find(name) == chosen.end()) chosen[name] = m;
    }
    if (!a.quiet) std::printf("\n");
    if (static_cast<int>(chosen.size()) == judged_bands) break;
  }
  for (int b = 0; b < kNumBands; ++b) {
    if (!judged(b)) continue;
    const std::string name = band_name(static_cast<Band>(b));
    if (chosen.find(name) == chosen.end()) {
      chosen[name] = a.choose_margins.back();
      std::fprintf(stderr, "tauguard-calibrate: warning: %s: outside its band on the evaluation logs at every margin up to %g; it takes %g\n",
                   name.c_str(), a.choose_margins.back(), a.choose_margins.back());
    }
  }
  if (!a.quiet) {
    std::printf("  chosen:");
    for (const auto& [name, m] : chosen) std::printf(" %s %g", name.c_str(), m);
    std::printf("\n\n");
  }
  fit_options.family_margin = chosen;
}

int run(const Args& a) {
  if (!a.calibration.empty()) {
    const Calibration c = load_calibration(a.calibration);
    write_text(a.header, calibration_header(c, a.calibration + " (sha256 " + sha256_file(a.calibration) + ")"));
    std::printf("header: %s\n", a.header.c_str());
    return 0;
  }
  LogReadOptions read = a.read;
  read.robot = a.robot;
  const std::vector<Log> train_logs = read_logs(a.train, read);
  const std::vector<Log> eval_logs = read_logs(a.eval, read);
  if (!eval_logs.empty() && eval_logs.front().header.control_period_s != train_logs.front().header.control_period_s) {
    throw LogError(a.eval.front() + ": another control period than the training logs'");
  }
  const RobotDefaults defaults = robot_defaults(read.robot);

  // Stage lines on stderr, so that a long replay is never silent.
  const auto stage = [&](const std::string& what) {
    if (a.quiet) return;
    std::fflush(stdout);  // in order with the tables when both go to one log
    std::fprintf(stderr, "tauguard-calibrate: %s\n", what.c_str());
  };
  std::vector<Series> training;
  ReplaySetup setup;
  stage("replay: " + std::to_string(train_logs.size()) + " training log(s) through the detector's double twin, the robot's defaults");
  for (const Log& l : train_logs) training.push_back(replay(l, nullptr, a.replay, &setup));
  FitOptions fit_options = a.fit;
  if (!a.choose_margins.empty()) {
    stage("choose margins: a fit and a replay of the evaluation logs per margin of the ladder");
    choose_margins(a, fit_options, training, eval_logs, defaults, setup);
  }
  stage("fit");
  const FitResult fitted = fit(training, defaults, fit_options);
  for (const auto& w : fitted.warnings) std::fprintf(stderr, "tauguard-calibrate: warning: %s\n", w.c_str());

  Calibration cal = make_calibration(fitted, defaults, setup.sample_time, setup.observer_gain, a.fit.margin);
  // The file has one margin field; per-family margins are recorded where a reader sees them.
  for (const auto& [family, m] : fit_options.family_margin) {
    char note[160];
    std::snprintf(note, sizeof note, "margin of the %s family: %.6g (%s), not %.6g", family.c_str(), m,
                  a.choose_margins.empty() ? "--family-margin" : "--choose-margins, on the evaluation logs", a.fit.margin);
    cal.notes.emplace_back(note);
  }
  for (std::size_t i = 0; i < train_logs.size(); ++i) {
    cal.sources.push_back({a.train[i], sha256_file(a.train[i]), train_logs[i].rows()});
  }
  for (std::size_t i = 0; i < eval_logs.size(); ++i) {
    cal.evaluation.push_back({a.eval[i], sha256_file(a.eval[i]), eval_logs[i].rows()});
  }

  // The bands with the calibration in force, as the detector computes them; the file keeps
  // the result (checks are not inputs of the replay, so adding them changes nothing above).
  stage("check: " + std::to_string(train_logs.size() + eval_logs.size()) + " log(s) replayed with the fit");
  const auto check = [&](const std::vector<Log>& logs) {
    std::vector<LogCheck> out;
    for (const Log& l : logs) out.push_back({l.file, check_bands(replay(l, &cal, a.replay))});
    return out;
  };
  const std::vector<LogCheck> train_check = check(train_logs), eval_check = check(eval_logs);
  cal.checks = check_records(fitted, train_check, eval_check);
  save_calibration(a.out, cal);
  if (!a.quiet) {
    std::printf("Robot %s, %zu training log(s), %zu evaluation log(s), margin %.3g, K_I %.3g, T %.4g s.\n\n",
                read.robot.c_str(), train_logs.size(), eval_logs.size(), a.fit.margin, setup.observer_gain.front(),
                setup.sample_time);
    std::fputs(fit_table(fitted, train_check, eval_check).c_str(), stdout);
    std::printf("\n%s", defaults_table(fitted, defaults).c_str());
    const std::string velocity = velocity_defaults_table(fitted, defaults);
    if (!velocity.empty()) std::printf("\n%s", velocity.c_str());
  }
  std::printf("\ncalibration: %s\n", a.out.c_str());
  if (!a.header.empty()) {
    write_text(a.header, calibration_header(cal, a.out + " (sha256 " + sha256_file(a.out) + ")"));
    std::printf("header: %s\n", a.header.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  try {
    if (!parse(argc, argv, args)) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  } catch (const UsageError& e) {
    return tauguard::apps::usage_error("tauguard-calibrate", e.what());
  }
  try {
    return run(args);
  } catch (const LogError& e) {
    std::fprintf(stderr, "tauguard-calibrate: %s\n", e.what());
    return 2;
  } catch (const CalibrationError& e) {
    std::fprintf(stderr, "tauguard-calibrate: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {  // an unknown robot or filter, bad metadata
    std::fprintf(stderr, "tauguard-calibrate: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-calibrate: %s\n", e.what());
    return 1;
  }
}
