#include "tauguard/apps/tauguard-fri-shim/shim_options.hpp"

#include "tauguard/apps/common/command_line.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace tauguard::fri {
namespace {

int parse_int(const std::string& option, const std::string& v, int lo, int hi) {
  int x = 0;
  const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || p != v.data() + v.size() || x < lo || x > hi) {
    throw std::invalid_argument(option + ": '" + v + "' is not an integer in " + std::to_string(lo) + ".." +
                                std::to_string(hi));
  }
  return x;
}

// A finite number >= 0 in `unit` ("seconds", "rad").
double parse_nonnegative(const std::string& option, const std::string& v, const char* unit) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || !std::isfinite(x) || x < 0) {
    throw std::invalid_argument(option + ": '" + v + "' is not a number of " + unit + " >= 0");
  }
  return x;
}

CommandedTorque commanded_torque(const std::string& v) {
  if (v == "sensor") return CommandedTorque::kSensor;
  if (v == "gravity") return CommandedTorque::kGravity;
  throw std::invalid_argument("--commanded-torque: '" + v + "' is not sensor or gravity");
}

// An integer option in lo..hi, into `to`.
void add_int(CLI::App& app, const std::string& option, int& to, int lo, int hi) {
  app.add_option_function<std::string>(option, [&to, option, lo, hi](const std::string& v) { to = parse_int(option, v, lo, hi); });
}

// The detector's side: the UDP socket, the KRL flags, the torque, calibration and log.
void add_detector_options(CLI::App& app, ShimOptions& o) {
  add_int(app, "--port", o.port, 0, 65535);
  app.add_option("--address", o.address);
  add_int(app, "--collision-bool", o.shim.collision_bool, 0, 16);
  add_int(app, "--stop-bool", o.shim.stop_bool, 0, 16);
  add_int(app, "--joint-int", o.shim.joint_int, 0, 16);
  add_int(app, "--fault-int", o.shim.fault_code_int, 0, 16);
  add_int(app, "--reset-bool", o.shim.reset_bool, 0, 16);
  app.add_option_function<std::string>("--commanded-torque", [&](const std::string& v) { o.shim.commanded_torque = commanded_torque(v); });
  app.add_option("--calibration", o.calibration_file);
  app.add_option("--log", o.shim.log_file);
  app.add_flag("--monitor-only", o.shim.monitor_only);
  app.add_option_function<std::string>("--stats-every", [&](const std::string& v) {
    o.stats_every_s = parse_nonnegative("--stats-every", v, "seconds");
  });
}

// --play and its settings.
void add_play_options(CLI::App& app, ShimOptions& o) {
  app.add_option("--play", o.play_file);
  app.add_option("--play-robot", o.play_robot);
  app.add_option_function<std::string>("--play-period", [&](const std::string& v) {
    o.play_period_s = parse_nonnegative("--play-period", v, "seconds");
    if (!(o.play_period_s > 0)) throw std::invalid_argument("--play-period: must be > 0");
  });
  app.add_option_function<std::string>("--play-start-tolerance", [&](const std::string& v) {
    o.play_start_tolerance_rad = parse_nonnegative("--play-start-tolerance", v, "rad");
  });
}

}  // namespace

const char* shim_usage() {
  return "usage: tauguard-fri-shim [options]\n"
         "\n"
         "The FRI remote for a KUKA LWR IV+ (KRC 2, FRI 1.x): answers every measurement datagram\n"
         "from the KRC with a command datagram that mirrors the KRC's own joint command (or, with\n"
         "--play, commands a trajectory) and carries the collision detector's verdict as KRL flags.\n"
         "docs/fri-shim.md has the details.\n"
         "\n"
         "  --port N                UDP port to listen on (default 49938; 0 = any free port)\n"
         "  --address A             IPv4 address to bind (default 0.0.0.0)\n"
         "  --collision-bool N      $FRI_FRM_BOOL[N]: latched collision (default 1; 0 = unused)\n"
         "  --stop-bool N           $FRI_FRM_BOOL[N]: collision or any fault (default 2; 0 = unused)\n"
         "  --joint-int N           $FRI_FRM_INT[N]: colliding joint 1..7, 0 none (default 1; 0 = unused)\n"
         "  --fault-int N           $FRI_FRM_INT[N]: fault code bits (default 2; 0 = unused)\n"
         "  --reset-bool N          $FRI_TO_BOOL[N] from KRL clears the latches (default 0 = never)\n"
         "  --commanded-torque S    the detector's tau_m: sensor (msrJntTrq, default) or gravity\n"
         "                          (gravity[], the command in joint impedance mode with zero stiffness)\n"
         "  --calibration FILE      a tauguard-calibrate result applied over the LWR's defaults\n"
         "  --log FILE              write every accepted datagram as a tauguard-log-1 CSV file\n"
         "  --monitor-only          never raise a flag (KRL block stays zero); report only\n"
         "  --stats-every SECONDS   print the counters periodically (default 0 = only on exit)\n"
         "  --play FILE             command this tauguard-trajectory-1 file (e.g. tauguard-excitation's)\n"
         "                          in FRI command mode, one position per cycle, once the robot stands\n"
         "                          at its start; a collision, a fault, a rejected datagram or leaving\n"
         "                          command mode stops it for good (the last position is held)\n"
         "  --play-robot FILE       the robot description the file is read for (default robots/lwr4.yaml)\n"
         "  --play-period S         the FRI cycle it is sampled at, which the KRC must run (default 0.001)\n"
         "  --play-start-tolerance R  rad: how close to the start every joint must be (default 0.005)\n"
         "  --help                  this text\n"
         "\n"
         "Stops cleanly on SIGINT or SIGTERM and prints the datagram counters by reason.\n";
}

ShimOptions parse_shim_options(int argc, const char* const* argv) {
  ShimOptions o;
  apps::CommandLine cli("tauguard-fri-shim");
  add_detector_options(cli.app(), o);
  add_play_options(cli.app(), o);
  try {
    o.help = !cli.parse(argc, argv);
  } catch (const apps::UsageError& e) {  // this parser's callers know std::invalid_argument
    throw std::invalid_argument(e.what());
  }
  if (o.shim.collision_bool != 0 && o.shim.collision_bool == o.shim.stop_bool) {
    throw std::invalid_argument("--stop-bool: " + std::to_string(o.shim.stop_bool) + " is already --collision-bool");
  }
  if (o.shim.joint_int != 0 && o.shim.joint_int == o.shim.fault_code_int) {
    throw std::invalid_argument("--fault-int: " + std::to_string(o.shim.fault_code_int) + " is already --joint-int");
  }
  return o;
}

}  // namespace tauguard::fri
