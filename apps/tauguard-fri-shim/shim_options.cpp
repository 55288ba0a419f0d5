#include "tauguard/apps/tauguard-fri-shim/shim_options.hpp"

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
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + ": needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--port") {
      o.port = parse_int(a, value(), 0, 65535);
    } else if (a == "--address") {
      o.address = value();
    } else if (a == "--collision-bool") {
      o.shim.collision_bool = parse_int(a, value(), 0, 16);
    } else if (a == "--stop-bool") {
      o.shim.stop_bool = parse_int(a, value(), 0, 16);
    } else if (a == "--joint-int") {
      o.shim.joint_int = parse_int(a, value(), 0, 16);
    } else if (a == "--fault-int") {
      o.shim.fault_code_int = parse_int(a, value(), 0, 16);
    } else if (a == "--reset-bool") {
      o.shim.reset_bool = parse_int(a, value(), 0, 16);
    } else if (a == "--commanded-torque") {
      const std::string v = value();
      if (v == "sensor") {
        o.shim.commanded_torque = CommandedTorque::kSensor;
      } else if (v == "gravity") {
        o.shim.commanded_torque = CommandedTorque::kGravity;
      } else {
        throw std::invalid_argument(a + ": '" + v + "' is not sensor or gravity");
      }
    } else if (a == "--calibration") {
      o.calibration_file = value();
    } else if (a == "--log") {
      o.shim.log_file = value();
    } else if (a == "--monitor-only") {
      o.shim.monitor_only = true;
    } else if (a == "--stats-every") {
      o.stats_every_s = parse_nonnegative(a, value(), "seconds");
    } else if (a == "--play") {
      o.play_file = value();
    } else if (a == "--play-robot") {
      o.play_robot = value();
    } else if (a == "--play-period") {
      o.play_period_s = parse_nonnegative(a, value(), "seconds");
      if (!(o.play_period_s > 0)) throw std::invalid_argument(a + ": must be > 0");
    } else if (a == "--play-start-tolerance") {
      o.play_start_tolerance_rad = parse_nonnegative(a, value(), "rad");
    } else {
      throw std::invalid_argument(a + ": unknown option (see --help)");
    }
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
