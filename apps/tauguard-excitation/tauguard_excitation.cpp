// tauguard-excitation: writes an excitation trajectory for identification as a
// tauguard-trajectory-1 file host_sim plays (docs/identification.md).
#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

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

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double number(const std::string& opt, const std::string& s) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) throw UsageError(opt + ": '" + s + "' is not a number");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  QuinticSearch s;
  FourierSearch fs;
  std::string robot_name, out, kind = "quintic";
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw UsageError(a + ": missing value");
        return argv[++i];
      };
      if (a == "--help") {
        std::fputs(kUsage, stdout);
        return 0;
      } else if (a == "--robot") {
        robot_name = value();
      } else if (a == "--out") {
        out = value();
      } else if (a == "--kind") {
        kind = value();
        if (kind != "quintic" && kind != "fourier") throw UsageError("--kind must be quintic or fourier, got '" + kind + "'");
      } else if (a == "--harmonics") {
        fs.harmonics = static_cast<int>(number(a, value()));
        if (fs.harmonics < 2 || fs.harmonics > 50) throw UsageError("--harmonics: must be in 2..50");
      } else if (a == "--base-frequency-hz") {
        fs.base_frequency_hz = number(a, value());
        if (!(fs.base_frequency_hz > 0)) throw UsageError("--base-frequency-hz: must be positive");
      } else if (a == "--periods") {
        fs.periods = static_cast<int>(number(a, value()));
        if (fs.periods < 1) throw UsageError("--periods: must be at least 1");
      } else if (a == "--evaluations") {
        fs.max_evaluations = static_cast<int>(number(a, value()));
        if (fs.max_evaluations < 1) throw UsageError("--evaluations: must be at least 1");
      } else if (a == "--seed") {
        fs.seed = static_cast<std::uint64_t>(number(a, value()));
      } else if (a == "--duration-s") {
        s.duration_s = number(a, value());
      } else if (a == "--candidates") {
        s.candidates = static_cast<int>(number(a, value()));
        if (s.candidates < 1) throw UsageError("--candidates: must be at least 1");
      } else if (a == "--first-seed") {
        s.first_seed = static_cast<std::uint64_t>(number(a, value()));
      } else if (a == "--joints") {
        std::istringstream in(value());
        std::string item;
        while (std::getline(in, item, ',')) s.joints.push_back(static_cast<int>(number("--joints", item)) - 1);
      } else if (a == "--margin-deg") {
        s.margin_rad = number(a, value()) * 3.14159265358979323846 / 180.0;
      } else if (a == "--speed-fraction") {
        s.speed_fraction = number(a, value());
      } else {
        throw UsageError("unknown argument '" + a + "' (see --help)");
      }
    }
    if (robot_name.empty() || out.empty()) throw UsageError("--robot and --out are required");
    fs.joints = s.joints;
    fs.margin_rad = s.margin_rad;
    fs.speed_fraction = s.speed_fraction;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "tauguard-excitation: %s\n", e.what());
    return 2;
  }
  try {
    const RobotModel& robot = robot_model(robot_name);
    const ColumnLayout layout = make_layout(robot, {});
    for (int j : s.joints) {
      if (j < 0 || j >= robot.dof) {
        std::fprintf(stderr, "tauguard-excitation: --joints: joint %d does not exist (%s has %d)\n", j + 1, robot.name.c_str(), robot.dof);
        return 2;
      }
    }
    if (kind == "fourier") {
      const FourierSearchResult r = search_fourier_excitation(robot, layout, fs);
      std::printf("fourier: %d harmonics on %g Hz, %d evaluations: condition number %.6g at the start, %.6g at the end (rank %d/%d)\n",
                  fs.harmonics, fs.base_frequency_hz, r.evaluations, r.start.condition_number, r.best.condition_number,
                  r.best.rank, r.best.columns);
      std::ofstream f(out);
      f << fourier_trajectory_file(robot, fs, r);
      if (!f) throw std::runtime_error(out + ": cannot write");
      std::printf("wrote %s (%g s)\n", out.c_str(), fs.periods / fs.base_frequency_hz);
      return 0;
    }
    const QuinticSearchResult r = search_quintic_excitation(robot, layout, s);
    std::printf("seed  condition number  rank/columns\n");
    for (const auto& c : r.candidates) {
      std::printf("%4llu  %16.6g  %d/%d%s\n", static_cast<unsigned long long>(c.seed), c.quality.condition_number,
                  c.quality.rank, c.quality.columns, &c == &r.candidates[r.best] ? "  <- written" : "");
    }
    std::ofstream f(out);
    f << quintic_trajectory_file(robot, r);
    if (!f) throw std::runtime_error(out + ": cannot write");
    std::printf("wrote %s\n", out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-excitation: %s\n", e.what());
    return 2;
  }
}
