// tauguard-excitation: writes an excitation trajectory for identification as a
// tauguard-trajectory-1 file host_sim plays (docs/identification.md).
#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/identification/excitation/fourier_excitation.hpp"
#include "tauguard/identification/excitation/quintic_excitation.hpp"

namespace {

using namespace tauguard::identification;

constexpr const char* kUsage = R"(Usage: tauguard-excitation --robot NAME --out FILE.yaml [--kind quintic|fourier] [options]

Writes an excitation trajectory for identification (a tauguard-trajectory-1 file that
host_sim and the FRI shim play), inside the joint position limits shrunk by a margin and a
fraction of the velocity and acceleration limits, judged by the condition number of the
column-scaled stacked regressor [Y_b | C+ C- Fv].

--kind quintic (default): random fifth-order polynomials between random set points (the
thesis's excitation; host_sim's random_quintic). Of --candidates seeds the best is written;
the table of candidates is printed.
--kind fourier: a finite Fourier series per joint (Swevers et al. 1997, the thesis's
reference [7]), centred in each range and at rest at the start and after every period,
its coefficients optimised (NLopt Subplex) for the condition number; each trial is scaled
into the limits. Prints the condition number at the start and at the end.

Options:
  --robot NAME          lwr4 or puma560
  --out FILE            the trajectory file
  --kind K              quintic or fourier (default quintic)
  --joints LIST         moved joints, 1-based, e.g. 1,2,3 (default all)
  --margin-deg D        taken off both ends of every range (default 10)
  --speed-fraction F    of the velocity and acceleration limits (default 0.5)
 quintic:
  --duration-s S        length of the trajectory (default 60)
  --candidates N        seeds tried (default 20)
  --first-seed N        the first seed (default 0)
 fourier:
  --harmonics L         harmonics per joint, >= 2 (default 5)
  --base-frequency-hz F the period is 1/F (default 0.1)
  --periods P           periods in the file (default 6)
  --evaluations N       of the condition number, at most (default 1500)
  --seed N              the random start (default 0)
  --help                this text

Exit status: 0 done, 1 a run-time failure, 2 a bad command line.
)";

using tauguard::apps::UsageError;

double number(const std::string& opt, const std::string& s) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) throw UsageError(opt + ": '" + s + "' is not a number");
  return v;
}

// --joints LIST: 1-based joint numbers, 0-based in the search.
std::vector<int> joint_list(const std::string& text) {
  std::vector<int> joints;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) joints.push_back(static_cast<int>(number("--joints", item)) - 1);
  return joints;
}

// An integer option whose value must be at least `min` ("--periods: must be at least 1").
void add_count(CLI::App& app, const std::string& option, int& to, int min) {
  app.add_option_function<std::string>(option, [&to, option, min](const std::string& v) {
    to = static_cast<int>(number(option, v));
    if (to < min) throw UsageError(option + ": must be at least " + std::to_string(min));
  });
}

// The command line as given.
struct ExcitationOptions {
  std::string robot_name, out, kind = "quintic";
  QuinticSearch quintic;  // its joints, margin and speed fraction are the Fourier search's too
  FourierSearch fourier;
};

// The random quintics' options, and those both kinds share.
void add_quintic_options(CLI::App& app, QuinticSearch& s) {
  app.add_option_function<std::string>("--joints", [&](const std::string& v) { s.joints = joint_list(v); });
  app.add_option_function<std::string>("--margin-deg", [&](const std::string& v) {
    s.margin_rad = number("--margin-deg", v) * 3.14159265358979323846 / 180.0;
  });
  app.add_option_function<std::string>("--speed-fraction", [&](const std::string& v) { s.speed_fraction = number("--speed-fraction", v); });
  app.add_option_function<std::string>("--duration-s", [&](const std::string& v) { s.duration_s = number("--duration-s", v); });
  add_count(app, "--candidates", s.candidates, 1);
  app.add_option_function<std::string>("--first-seed", [&](const std::string& v) {
    s.first_seed = static_cast<std::uint64_t>(number("--first-seed", v));
  });
}

// The Fourier series' options.
void add_fourier_options(CLI::App& app, FourierSearch& fs) {
  app.add_option_function<std::string>("--harmonics", [&](const std::string& v) {
    fs.harmonics = static_cast<int>(number("--harmonics", v));
    if (fs.harmonics < 2 || fs.harmonics > 50) throw UsageError("--harmonics: must be in 2..50");
  });
  app.add_option_function<std::string>("--base-frequency-hz", [&](const std::string& v) {
    fs.base_frequency_hz = number("--base-frequency-hz", v);
    if (!(fs.base_frequency_hz > 0)) throw UsageError("--base-frequency-hz: must be positive");
  });
  add_count(app, "--periods", fs.periods, 1);
  add_count(app, "--evaluations", fs.max_evaluations, 1);
  app.add_option_function<std::string>("--seed", [&](const std::string& v) { fs.seed = static_cast<std::uint64_t>(number("--seed", v)); });
}

// Fills o; false after --help. Throws UsageError for a bad command line.
bool parse_command_line(int argc, char** argv, ExcitationOptions& o) {
  tauguard::apps::CommandLine cli("tauguard-excitation");
  CLI::App& app = cli.app();
  app.add_option("--robot", o.robot_name);
  app.add_option("--out", o.out);
  app.add_option_function<std::string>("--kind", [&](const std::string& v) {
    if (v != "quintic" && v != "fourier") throw UsageError("--kind must be quintic or fourier, got '" + v + "'");
    o.kind = v;
  });
  add_quintic_options(app, o.quintic);
  add_fourier_options(app, o.fourier);
  if (!cli.parse(argc, argv)) return false;
  if (o.robot_name.empty() || o.out.empty()) throw UsageError("--robot and --out are required");
  o.fourier.joints = o.quintic.joints;
  o.fourier.margin_rad = o.quintic.margin_rad;
  o.fourier.speed_fraction = o.quintic.speed_fraction;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  ExcitationOptions o;
  try {
    if (!parse_command_line(argc, argv, o)) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  } catch (const UsageError& e) {
    return tauguard::apps::usage_error("tauguard-excitation", e.what());
  }
  try {
    const RobotModel& robot = robot_model(o.robot_name);
    const ColumnLayout layout = make_layout(robot, {});
    for (int j : o.quintic.joints) {
      if (j < 0 || j >= robot.dof) {
        std::fprintf(stderr, "tauguard-excitation: --joints: joint %d does not exist (%s has %d)\n", j + 1, robot.name.c_str(), robot.dof);
        return 2;
      }
    }
    if (o.kind == "fourier") {
      const FourierSearchResult r = search_fourier_excitation(robot, layout, o.fourier);
      std::printf("fourier: %d harmonics on %g Hz, %d evaluations: condition number %.6g at the start, %.6g at the end (rank %d/%d)\n",
                  o.fourier.harmonics, o.fourier.base_frequency_hz, r.evaluations, r.start.condition_number, r.best.condition_number,
                  r.best.rank, r.best.columns);
      std::ofstream f(o.out);
      f << fourier_trajectory_file(robot, o.fourier, r);
      if (!f) throw std::runtime_error(o.out + ": cannot write");
      std::printf("wrote %s (%g s)\n", o.out.c_str(), o.fourier.periods / o.fourier.base_frequency_hz);
      return 0;
    }
    const QuinticSearchResult r = search_quintic_excitation(robot, layout, o.quintic);
    std::printf("seed  condition number  rank/columns\n");
    for (const auto& c : r.candidates) {
      std::printf("%4llu  %16.6g  %d/%d%s\n", static_cast<unsigned long long>(c.seed), c.quality.condition_number,
                  c.quality.rank, c.quality.columns, &c == &r.candidates[r.best] ? "  <- written" : "");
    }
    std::ofstream f(o.out);
    f << quintic_trajectory_file(robot, r);
    if (!f) throw std::runtime_error(o.out + ": cannot write");
    std::printf("wrote %s\n", o.out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-excitation: %s\n", e.what());
    return 2;
  }
}
