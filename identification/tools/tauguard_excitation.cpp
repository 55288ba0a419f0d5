// tauguard-excitation: writes an excitation trajectory for identification as a
// tauguard-trajectory-1 file host_sim plays (docs/identification.md).
#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "excitation/quintic_excitation.hpp"

namespace {

using namespace tauguard::identification;

constexpr const char* kUsage = R"(Usage: tauguard-excitation --robot NAME --out FILE.yaml [options]

Random fifth-order polynomials between random set points inside the joint position limits
(shrunk by a margin), each segment within a fraction of the velocity and acceleration
limits (host_sim's random_quintic trajectory). Of --candidates seeds, the one whose
trajectory gives the smallest condition number of the column-scaled stacked regressor
[Y_b | C+ C- Fv] is written; the table of candidates is printed.

Options:
  --robot NAME          lwr4 or puma560
  --out FILE            the trajectory file (tauguard-trajectory-1, kind random_quintic)
  --duration-s S        length of the trajectory (default 60)
  --candidates N        seeds tried (default 20)
  --first-seed N        the first seed (default 0)
  --joints LIST         moved joints, 1-based, e.g. 1,2,3 (default all)
  --margin-deg D        taken off both ends of every range (default 10)
  --speed-fraction F    of the velocity and acceleration limits (default 0.5)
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
  std::string robot_name, out;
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
  } catch (const UsageError& e) {
    std::fprintf(stderr, "tauguard-excitation: %s\n", e.what());
    return 2;
  }
  try {
    const RobotModel& robot = robot_model(robot_name);
    const ColumnLayout layout = make_layout(robot, {});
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
