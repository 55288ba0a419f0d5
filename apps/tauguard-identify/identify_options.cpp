#include "tauguard/apps/tauguard-identify/identify_options.hpp"

#include "tauguard/apps/common/command_line.hpp"

#include <charconv>
#include <cmath>

namespace tauguard::identification {

const char* const kIdentifyUsage = R"(Usage: tauguard-identify --robot NAME [options] LOG.csv [LOG.csv ...]

Identifies the base parameters and the friction of a robot (thesis Chapter 2;
docs/identification.md) from tauguard-log-1 logs (tauguard-sim --log, the FRI shim, any robot
that writes the format of docs/calibration.md):
  1. the chosen torques are checked for clipping; q and the torques are low-passed by a
     zero-phase (forward-backward) Butterworth, qd and qdd are central differences of the
     filtered q, the ends are dropped and the rest down-sampled;
  2. the stacked regression tau = [Y_b(q, qd, qdd) | friction] [theta_b; C+; C-; Fv]
     (eq. 2.13) is reduced segment by segment (--segment-s) and the segments combined
     (meta-analysis: the same as one regression on all the data);
  3. ordinary least squares (QR) with covariance sigma^2 (W^T W)^-1, t-statistics and
     Johnson's relative weights; parameters whose |t| and relative weight are both below
     the thresholds are eliminated and the rest refitted until nothing changes;
  4. the Table 2.7-style report is printed and the parameter file written.
Data that cannot identify a parameter (never excited, collinear, too few samples, NaN,
clipped torques) stop with a diagnosis that names it; no estimate is written.

Options:
  --robot NAME            lwr4 or puma560 (the generated model whose Y_b is used)
  --torque SRC            sensor (tau_s columns, default) or commanded (tau_m)
  --out FILE              the parameter file (tauguard-identification-1 YAML)
  --cutoff-hz F           zero-phase low-pass cut-off (default 10)
  --filter-order N        Butterworth order of one pass, 1..8 (default 4)
  --downsample K          keep every K-th sample after differentiation (default 10)
  --edge-s S              seconds dropped at both ends of every log (default 3 / cutoff)
  --clip-fraction F       |tau| at F of the torque limit or more is clipping (default 0.98)
  --segment-s S           meta-analysis segment length in s (default 60)
  --t-threshold T         elimination: |t| below T ... (default 145, the thesis's)
  --weight-threshold P    ... and relative weight below P percent of R^2 (default 0.5)
  --no-elimination        plain least squares: report and write the first fit
  --no-coulomb            no C+ / C- columns
  --no-viscous            no viscous columns
  --deadband V            |qd| at or below V rad/s selects no Coulomb column (default 0.001)
  --min-speed V           a joint's equations slower than V rad/s are left out: its
                          filtered Coulomb step follows no model there (default 0.1)
  --elasticity            the joint-elasticity term of eq. 2.12: a column D_j / K_j (s)
                          per joint times -d/dt of the filtered joint torque, for the
                          torque sensors of flexible joints (needs --torque sensor)
  --keep-friction         never eliminate friction (and elasticity) columns
  --confidence-sigmas K   bounds in the file are K standard errors (default 3)
  --quiet                 no report, only the file
  --help                  this text

Exit status: 0 done, 1 data that cannot identify (diagnosis printed), 2 a bad command line
or log.
)";

namespace {

using apps::UsageError;

double number(const std::string& option, const std::string& text) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) {
    throw UsageError(option + ": '" + text + "' is not a number");
  }
  return v;
}

double positive(const std::string& option, const std::string& text) {
  const double v = number(option, text);
  if (!(v > 0)) throw UsageError(option + ": '" + text + "' must be positive");
  return v;
}

int integer(const std::string& option, const std::string& text, int min) {
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < min) {
    throw UsageError(option + ": '" + text + "' is not an integer >= " + std::to_string(min));
  }
  return v;
}

// --torque SRC: sensor or commanded.
TorqueSource torque_source(const std::string& name) {
  if (name == "sensor") return TorqueSource::sensor;
  if (name == "commanded") return TorqueSource::commanded;
  throw UsageError("--torque: '" + name + "' is neither sensor nor commanded");
}

// The data's preparation: the torques, the filter, the samples kept.
void add_preparation_options(CLI::App& app, IdentifyOptions& o) {
  SamplePreparation& p = o.preparation;
  app.add_option_function<std::string>("--torque", [&](const std::string& v) {
    p.torque = torque_source(v);
    o.torque_name = v;
  });
  app.add_option_function<std::string>("--cutoff-hz", [&](const std::string& v) { p.cutoff_hz = positive("--cutoff-hz", v); });
  app.add_option_function<std::string>("--filter-order", [&](const std::string& v) { p.filter_order = integer("--filter-order", v, 1); });
  app.add_option_function<std::string>("--downsample", [&](const std::string& v) { p.downsample = integer("--downsample", v, 1); });
  app.add_option_function<std::string>("--edge-s", [&](const std::string& v) {
    p.edge_s = number("--edge-s", v);
    if (p.edge_s < 0) throw UsageError("--edge-s: must not be negative");
  });
  app.add_option_function<std::string>("--clip-fraction", [&](const std::string& v) { p.clip_fraction = positive("--clip-fraction", v); });
}

// The regression: its columns, the rows it uses, the elimination and the bounds.
void add_fit_options(CLI::App& app, IdentifyOptions& o) {
  app.add_option_function<std::string>("--segment-s", [&](const std::string& v) { o.segment_s = positive("--segment-s", v); });
  app.add_option_function<std::string>("--t-threshold", [&](const std::string& v) { o.elimination.t_threshold = number("--t-threshold", v); });
  app.add_option_function<std::string>("--weight-threshold", [&](const std::string& v) {
    o.elimination.weight_threshold_percent = number("--weight-threshold", v);
  });
  app.add_flag_callback("--no-elimination", [&] { o.eliminate = false; });
  app.add_flag_callback("--no-coulomb", [&] { o.friction.coulomb = false; });
  app.add_flag_callback("--no-viscous", [&] { o.friction.viscous = false; });
  app.add_option_function<std::string>("--deadband", [&](const std::string& v) { o.friction.velocity_deadband = number("--deadband", v); });
  app.add_option_function<std::string>("--min-speed", [&](const std::string& v) { o.rows.min_speed = number("--min-speed", v); });
  app.add_flag("--elasticity", o.elasticity);
  app.add_flag("--keep-friction", o.keep_friction);
  app.add_option_function<std::string>("--confidence-sigmas", [&](const std::string& v) {
    o.confidence_sigmas = positive("--confidence-sigmas", v);
  });
}

}  // namespace

IdentifyOptions parse_identify_options(int argc, char** argv) {
  IdentifyOptions o;
  apps::CommandLine cli("tauguard-identify");
  CLI::App& app = cli.app();
  app.add_option("logs", o.logs);
  app.add_option("--robot", o.robot);
  app.add_option("--out", o.out);
  add_preparation_options(app, o);
  add_fit_options(app, o);
  app.add_flag("--quiet", o.quiet);
  if (!cli.parse(argc, argv)) {
    o.help = true;
    return o;
  }
  if (o.robot.empty()) throw UsageError("--robot is required (lwr4 or puma560)");
  if (o.logs.empty()) throw UsageError("no log given");
  if (o.elasticity && o.preparation.torque != TorqueSource::sensor) {
    throw UsageError("--elasticity needs --torque sensor: eq. 2.12's term is d/dt of the joint torque sensor's reading");
  }
  return o;
}

}  // namespace tauguard::identification
