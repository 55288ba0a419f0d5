#include "tauguard/apps/tauguard-band/band_options.hpp"

#include "tauguard/apps/common/command_line.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace tauguard::calibration::band {

const char* const kBandUsage = R"(usage: tauguard-band --robot FILE --trajectory FILE [--trajectory FILE ...] [options]

Measures the model-based band of the thesis's eq. 3.36 for a robot and its trajectories:
B_Q (eq. 3.26) as the largest |Q^_k - Q_k| of every component of Q = [qdd_i; qd_i qd_j (i<j);
qd_i^2; 1] (eq. 3.11, 3.18) when the reference positions, with the given noise, go through
the detector's own velocity and acceleration estimate (the generated filter FILTER, double
precision) - the Table 3.1 procedure; B_Theta from --theta-relative (eq. 3.40) or from
identification confidence intervals (--theta-bounds); and the per-joint constant of B_c,
|tau~_L| + |tau~_fr| + B_d, with |tau~_fr| from the friction parameters' uncertainty over the
trajectories' velocities. Prints the bounds and writes a tauguard-model-band-1 file.

options:
  --robot FILE                robot description: tauguard YAML or URDF (.urdf)
  --urdf-overrides FILE       for URDF input (as tauguard-gen)
  --trajectory FILE           tauguard-trajectory-1 file (repeatable; B_Q is the largest over all)
  --filter NAME               generated design (firmware/generated/filters/), default
                              butterworth5_20hz_1khz; the estimator runs at its sample rate
  --encoder-counts N          quantise the angles to N counts per revolution (default 0: none)
  --noise-sigma S             add white Gaussian noise of S rad to the angles (default 0)
  --seed N                    noise seed (default 1); trajectory k (from 0) uses N + k
  --skip S                    compare from S seconds on (default: the filter's start-up
                              transient for a trajectory that starts in motion, 0 at rest)
  --theta-relative R          B_Theta = R |theta_hat| (eq. 3.40; default 0.02)
  --theta-bounds FILE         B_Theta absolute, from a tauguard-theta-bounds-1 file of
                              confidence-interval half-widths, or from tauguard-identify's
                              parameter file (its bounds; instead of --theta-relative)
  --friction-uncertainty U    relative uncertainty of every friction parameter (default 0.1)
  --friction-deadband D       rad/s, the detector's Coulomb dead band (default 0.01)
  --tau-l-error X[,X...]      |tau~_L| in N m, one for all joints or one per joint (default 0,
                              an assumption: the torque measurement's error)
  --b-d X[,X...]              B_d in N m, one or one per joint (default 0, an assumption)
  --out FILE                  write the band file (tauguard-model-band-1)
  --help                      this text

The compared window of each trajectory: from the skip to its end plus one transient length.
exit status: 0 success, 2 bad input (options, files), 1 a run-time failure.
)";

namespace {

double number(const std::string& option, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
    throw UsageError(option + ": '" + text + "' is not a finite number");
  }
  return v;
}

double non_negative(const std::string& option, const std::string& text) {
  const double v = number(option, text);
  if (v < 0) throw UsageError(option + ": must be >= 0, got " + text);
  return v;
}

std::vector<double> non_negative_list(const std::string& option, const std::string& text) {
  std::vector<double> v;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(',', start);
    v.push_back(non_negative(option, text.substr(start, at == std::string::npos ? std::string::npos : at - start)));
    if (at == std::string::npos) return v;
    start = at + 1;
  }
}

// --seed N: a non-negative integer.
std::uint64_t seed(const std::string& v) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long s = std::strtoull(v.c_str(), &end, 10);
  if (v.empty() || v[0] == '-' || end != v.c_str() + v.size() || errno == ERANGE) {
    throw UsageError("--seed: '" + v + "' is not a non-negative integer");
  }
  return s;
}

// An option whose value is >= 0, into `to`.
template <class T>
CLI::Option* add_non_negative(CLI::App& app, const std::string& option, T& to) {
  return app.add_option_function<std::string>(option, [&to, option](const std::string& v) { to = non_negative(option, v); });
}

}  // namespace

BandOptions parse_band_options(const std::vector<std::string>& args) {
  BandOptions o;
  apps::CommandLine cli("tauguard-band");
  CLI::App& app = cli.app();
  app.add_option("--robot", o.robot_path);
  app.add_option("--urdf-overrides", o.urdf_overrides);
  apps::repeatable(app.add_option("--trajectory", o.trajectories));
  app.add_option("--filter", o.filter);
  add_non_negative(app, "--encoder-counts", o.encoder_counts);
  add_non_negative(app, "--noise-sigma", o.noise_sigma);
  app.add_option_function<std::string>("--seed", [&](const std::string& v) { o.seed = seed(v); });
  add_non_negative(app, "--skip", o.skip_s);
  const CLI::Option* theta_relative = add_non_negative(app, "--theta-relative", o.theta_relative);
  app.add_option("--theta-bounds", o.theta_bounds_path);
  add_non_negative(app, "--friction-uncertainty", o.friction_uncertainty);
  add_non_negative(app, "--friction-deadband", o.friction_deadband);
  app.add_option_function<std::string>("--tau-l-error", [&](const std::string& v) { o.tau_l_error = non_negative_list("--tau-l-error", v); });
  app.add_option_function<std::string>("--b-d", [&](const std::string& v) { o.b_d = non_negative_list("--b-d", v); });
  app.add_option("--out", o.out_path);
  if (!cli.parse(args)) {
    o.help = true;
    return o;
  }
  if (o.robot_path.empty()) throw UsageError("--robot: required");
  if (o.trajectories.empty()) throw UsageError("--trajectory: at least one is required");
  if (theta_relative->count() > 0 && !o.theta_bounds_path.empty()) {
    throw UsageError("--theta-relative and --theta-bounds: give one of them (B_Theta is relative or absolute)");
  }
  return o;
}

}  // namespace tauguard::calibration::band
