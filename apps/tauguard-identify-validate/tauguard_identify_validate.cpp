// tauguard-identify-validate: an identification result (tauguard-identification-1, from
// tauguard-identify) against the truth of simulated data: every base parameter against the
// robot's shipped value (host_sim's truth when the scene has no model error), whether the
// truth lies within the reported bound, the friction against the scene's, and the torque
// prediction error on held-out logs. The validation of docs/identification.md runs it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/identification/data/log_samples.hpp"
#include "tauguard/formats/robot/identified_parameters.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/formats/log/log_reader.hpp"
#include "tauguard/identification/model/robot_model.hpp"

namespace {

using namespace tauguard::identification;

constexpr const char* kUsage = R"(Usage: tauguard-identify-validate --parameters P.yaml [options] [--heldout LOG.csv ...]

Checks an identification result (tauguard-identify --out) of simulated data against the
truth: each base parameter against the robot's shipped value (the simulator's truth when
the scene has no model error), its error, and whether the truth lies within the reported
bound (the B_Theta~ of the model-based threshold); the Coulomb and viscous friction
against the scene's; and, for each held-out log, the RMS error of the torque the
identified model predicts (Y_b theta + friction) against the log's.

Options:
  --parameters FILE     the identification result (its robot and torque source are used)
  --link-coulomb LIST   the scene's link-side Coulomb levels, N m, one per joint (default 0)
  --sensor-bias B       the torque sensor's bias, N m (default 0; sensor data only)
  --robot-description F the plant's robot file (robots/<robot>.yaml): its friction, LuGre
                        included, is the motor-side truth (default: the Coulomb and viscous
                        values the generated model ships)
  --friction-truth W    where the friction the data carry sits: motor+link (the motor-side
                        friction of the robot's model plus the link side) or link (the link
                        side alone); default: motor+link for commanded torque, link for the
                        torque sensor (host_sim's plant puts the motor's friction on the
                        motor side of the sensor)
  --heldout LOG.csv     a log not used for the fit (repeatable)
  --cutoff-hz F         the held-out logs' zero-phase low-pass (default 10, as tauguard-identify)
  --help                this text

The friction's truth: motor+link gives C+ = motor C+ + link + bias, C- = motor C- - link +
bias, Fv = motor Fv; link gives C+ = link + bias, C- = -link + bias, Fv = 0 (the bias only
for torque-sensor data). A LuGre joint's motor side is its steady state at speed,
C+- = +-Fc and Fv = sigma2; its Stribeck term (Fs - Fc) exp(-|v|/vs) is not in the
regression's model, so its estimates carry that bias at low speed.
Exit status: 0 done, 2 a bad command line or file.
)";

constexpr double kMinSpeed = 0.1;  // rad/s, tauguard-identify's default row selection

using tauguard::apps::UsageError;

struct Estimate {
  std::string name;
  double truth = 0, value = 0, bound = 0;
  bool significant = false;
};

std::vector<double> list(const std::string& flag, const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v)) throw UsageError(flag + ": '" + item + "' is not a number");
    out.push_back(v);
  }
  return out;
}

// One number: the first of a list, which must not be empty.
double first_number(const std::string& flag, const std::string& text) {
  const std::vector<double> v = list(flag, text);
  if (v.empty()) throw UsageError(flag + ": '' is not a number");
  return v.front();
}

Estimate estimate_of(const tauguard::robot::IdentifiedParameter& p, const std::string& name, double truth) {
  return {name, truth, p.value, p.bound, p.significant};
}

// A table of estimates and its summary; returns the number not covered by their bound.
int report(const char* title, const std::vector<Estimate>& es) {
  std::printf("\n%s\n%-10s %14s %14s %12s %12s %8s  %s\n", title, "name", "truth", "estimate", "error", "bound", "kept",
              "truth within bound");
  int covered = 0, kept = 0;
  std::vector<double> rel;
  double scale = 0;
  for (const Estimate& e : es) scale = std::max(scale, std::fabs(e.truth));
  for (const Estimate& e : es) {
    const double err = e.value - e.truth;
    const bool in = std::fabs(err) <= e.bound;
    covered += in ? 1 : 0;
    if (e.significant) {
      ++kept;
      // Relative errors only where the truth is not negligible (1e-3 of the largest).
      if (std::fabs(e.truth) > 1e-3 * scale) rel.push_back(std::fabs(err) / std::fabs(e.truth));
    }
    std::printf("%-10s %14.6g %14.6g %12.3g %12.3g %8s  %s\n", e.name.c_str(), e.truth, e.value, err, e.bound,
                e.significant ? "yes" : "-", in ? "yes" : "NO");
  }
  std::sort(rel.begin(), rel.end());
  std::printf("%zu parameters, %d kept; truth within the bound for %d of %zu", es.size(), kept, covered, es.size());
  if (!rel.empty()) {
    std::printf("; relative error of the kept ones (truth > 1e-3 of the largest, %zu): median %.3g %%, max %.3g %%",
                rel.size(), 100 * rel[rel.size() / 2], 100 * rel.back());
  }
  std::printf("\n");
  return static_cast<int>(es.size()) - covered;
}

// The command line as given.
struct ValidateOptions {
  std::string parameters;
  std::vector<std::string> heldout;
  std::vector<double> link_coulomb;
  double bias = 0, cutoff = 10;
  std::string friction_truth, description_file;
};

// Fills o; false after --help. Throws UsageError for a bad command line.
bool parse_command_line(int argc, char** argv, ValidateOptions& o) {
  tauguard::apps::CommandLine cli("tauguard-identify-validate");
  CLI::App& app = cli.app();
  app.add_option("--parameters", o.parameters);
  tauguard::apps::repeatable(app.add_option("--heldout", o.heldout));
  app.add_option_function<std::string>("--link-coulomb", [&](const std::string& v) { o.link_coulomb = list("--link-coulomb", v); });
  app.add_option_function<std::string>("--sensor-bias", [&](const std::string& v) { o.bias = first_number("--sensor-bias", v); });
  app.add_option("--robot-description", o.description_file);
  app.add_option_function<std::string>("--friction-truth", [&](const std::string& v) {
    if (v != "motor+link" && v != "link") throw UsageError("--friction-truth must be motor+link or link, got '" + v + "'");
    o.friction_truth = v;
  });
  app.add_option_function<std::string>("--cutoff-hz", [&](const std::string& v) {
    o.cutoff = first_number("--cutoff-hz", v);
    if (!(o.cutoff > 0)) throw UsageError("--cutoff-hz: must be positive");
  });
  if (!cli.parse(argc, argv)) return false;
  if (o.parameters.empty()) throw UsageError("--parameters is required");
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  ValidateOptions o;
  try {
    if (!parse_command_line(argc, argv, o)) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  } catch (const UsageError& e) {
    return tauguard::apps::usage_error("tauguard-identify-validate", e.what());
  }
  try {
    tauguard::robot::IdentifiedParameters id;
    try {
      id = tauguard::robot::load_identified_parameters(o.parameters);
    } catch (const tauguard::robot::DescriptionError& e) {
      throw UsageError(e.what());
    }
    const RobotModel& robot = robot_model(id.robot);
    const std::string& torque = id.torque;
    if (torque != "sensor" && torque != "commanded") {
      throw UsageError(o.parameters + ": torque: '" + torque + "': only sensor or commanded data can be checked here");
    }
    if (o.link_coulomb.empty()) o.link_coulomb.assign(static_cast<std::size_t>(robot.dof), 0.0);
    if (static_cast<int>(o.link_coulomb.size()) != robot.dof) {
      throw UsageError("--link-coulomb: " + std::to_string(o.link_coulomb.size()) + " values, " + robot.name + " has " +
                       std::to_string(robot.dof) + " joints");
    }

    // Base parameters, in the robot's order.
    if (id.base.size() != robot.base_names.size()) {
      throw UsageError(o.parameters + ": base_parameters: expected " + std::to_string(robot.base_names.size()) +
                       " entries for " + robot.name);
    }
    std::vector<Estimate> base;
    std::vector<double> theta;
    for (std::size_t b = 0; b < id.base.size(); ++b) {
      const std::string& name = id.base[b].name;
      if (name != robot.base_names[b]) {
        throw UsageError(o.parameters + ": base_parameters[" + std::to_string(b) + "]: '" + name + "', expected '" +
                         robot.base_names[b] + "'");
      }
      base.push_back(estimate_of(id.base[b], name, robot.base_values[b]));
      theta.push_back(base.back().value);
    }
    // Friction.
    // The motor-side friction's truth: the plant's description when given (LuGre joints by
    // their steady state at speed), else the generated model's shipped values.
    std::vector<double> motor_cp = robot.coulomb_positive, motor_cn = robot.coulomb_negative, motor_fv = robot.viscous;
    if (!o.description_file.empty()) {
      const tauguard::robot::RobotDescription d = tauguard::robot::load(o.description_file);
      if (d.dof() != robot.dof) throw UsageError("--robot-description: " + o.description_file + " is not a " + robot.name);
      for (int j = 0; j < robot.dof; ++j) {
        const auto& f = d.joints[static_cast<std::size_t>(j)].friction;
        const auto u = static_cast<std::size_t>(j);
        if (f.lugre) {
          motor_cp[u] = f.lugre->coulomb;
          motor_cn[u] = -f.lugre->coulomb;
          motor_fv[u] = f.lugre->sigma2;
        } else {
          motor_cp[u] = f.coulomb_pos;
          motor_cn[u] = f.coulomb_neg;
          motor_fv[u] = f.viscous;
        }
      }
    }
    const bool sensor = torque == "sensor";
    const bool motor_side_in_data = o.friction_truth.empty() ? !sensor : o.friction_truth == "motor+link";
    const double data_bias = sensor ? o.bias : 0.0;
    std::vector<Estimate> friction;
    std::vector<double> cp(static_cast<std::size_t>(robot.dof), 0.0), cn = cp, fv = cp;
    for (int j = 0; j < robot.dof; ++j) {
      const auto u = static_cast<std::size_t>(j);
      const double lc = o.link_coulomb[u];
      const double t_cp = (motor_side_in_data ? motor_cp[u] : 0.0) + lc + data_bias;
      const double t_cn = (motor_side_in_data ? motor_cn[u] : 0.0) - lc + data_bias;
      const double t_fv = motor_side_in_data ? motor_fv[u] : 0.0;
      if (u >= id.friction.size() || !id.friction[u].any()) continue;  // friction columns off in the fit
      const tauguard::robot::IdentifiedFriction& entry = id.friction[u];
      const std::string jn = std::to_string(j + 1);
      if (entry.coulomb_positive) friction.push_back(estimate_of(*entry.coulomb_positive, "Fc+" + jn, t_cp));
      if (entry.coulomb_negative) friction.push_back(estimate_of(*entry.coulomb_negative, "Fc-" + jn, t_cn));
      if (entry.viscous) friction.push_back(estimate_of(*entry.viscous, "Fv" + jn, t_fv));
      cp[u] = entry.coulomb_positive ? entry.coulomb_positive->value : 0.0;
      cn[u] = entry.coulomb_negative ? entry.coulomb_negative->value : 0.0;
      fv[u] = entry.viscous ? entry.viscous->value : 0.0;
    }

    std::printf("%s: %s (%s torque, %s)\n", o.parameters.c_str(), robot.name.c_str(), torque.c_str(),
                id.fit.method.c_str());
    report("base parameters (truth: the shipped model)", base);
    if (!friction.empty()) report("friction (truth: the scene's)", friction);

    // Held-out torque prediction.
    for (const std::string& path : o.heldout) {
      tauguard::calibration::LogReadOptions read;
      read.robot = robot.name;
      const auto log = tauguard::calibration::read_log(path, read);
      SamplePreparation prep;
      prep.torque = sensor ? TorqueSource::sensor : TorqueSource::commanded;
      prep.cutoff_hz = o.cutoff;
      const Samples s = prepare_samples(log, robot, prep);
      const int n = robot.dof, nb = static_cast<int>(theta.size());
      std::vector<double> y(static_cast<std::size_t>(n * nb)), sum_sq(static_cast<std::size_t>(n), 0.0);
      // Also over the rows the fit itself uses (|qd_j| >= 0.1 rad/s, tauguard-identify's
      // --min-speed): near a reversal the Coulomb term's sign is not in the model.
      std::vector<double> moving_sq(static_cast<std::size_t>(n), 0.0);
      std::vector<long> moving(static_cast<std::size_t>(n), 0);
      for (int k = 0; k < s.count(); ++k) {
        const auto row = static_cast<std::size_t>(k * n);
        robot.base_regressor(&s.q[row], &s.qd[row], &s.qdd[row], y.data());
        for (int j = 0; j < n; ++j) {
          const auto u = static_cast<std::size_t>(j);
          double tau = 0;
          for (int b = 0; b < nb; ++b) tau += y[u * static_cast<std::size_t>(nb) + static_cast<std::size_t>(b)] * theta[static_cast<std::size_t>(b)];
          const double v = s.qd[row + u];
          tau += (v > 0 ? cp[u] : (v < 0 ? cn[u] : 0.0)) + fv[u] * v;
          const double e = s.tau[row + u] - tau;
          sum_sq[u] += e * e;
          if (std::fabs(v) >= kMinSpeed) {
            moving_sq[u] += e * e;
            ++moving[u];
          }
        }
      }
      std::printf("\nheld-out %s: %d samples; torque prediction RMS error per joint (N m):", path.c_str(), s.count());
      double total = 0;
      for (int j = 0; j < n; ++j) {
        const double rms = std::sqrt(sum_sq[static_cast<std::size_t>(j)] / std::max(1, s.count()));
        total += sum_sq[static_cast<std::size_t>(j)];
        std::printf(" %.4f", rms);
      }
      std::printf("; all joints %.4f\n", std::sqrt(total / std::max(1, s.count() * n)));
      std::printf("  on the rows the fit uses (|qd_j| >= %.1f rad/s):", kMinSpeed);
      double mt = 0;
      long mc = 0;
      for (int j = 0; j < n; ++j) {
        const auto u = static_cast<std::size_t>(j);
        std::printf(" %.4f", std::sqrt(moving_sq[u] / static_cast<double>(std::max(1L, moving[u]))));
        mt += moving_sq[u];
        mc += moving[u];
      }
      std::printf("; all joints %.4f\n", std::sqrt(mt / static_cast<double>(std::max(1L, mc))));
    }
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "tauguard-identify-validate: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-identify-validate: %s\n", e.what());
    return 2;
  }
}
