// tauguard-fake-krc: plays the KUKA controller's side of FRI from the simulated LWR against
// an FRI remote (tauguard-fri-shim), and reports the replies, their latency and the flags.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/host_sim/fri_krc/fake_krc.hpp"

namespace {

using tauguard::apps::UsageError;

const char* kUsage =
    "usage: tauguard-fake-krc [options]\n"
    "\n"
    "Runs the simulated LWR (PD control with gravity compensation on a slow motion, a scheduled\n"
    "push on one link) and sends one FRI measurement datagram per 1 ms cycle to the remote,\n"
    "waits for each reply and checks it; on the collision flag it holds the arm. Prints the\n"
    "reply counts, the latency (median, 99th percentile, max) and when the flag came.\n"
    "\n"
    "  --address A          the remote's IPv4 address (default 127.0.0.1)\n"
    "  --port N             the remote's UDP port (default 49938)\n"
    "  --duration S         simulated seconds (default 2)\n"
    "  --real-time          pace the cycles at 1 kHz of wall time (default: as fast as replies come)\n"
    "  --timeout S          wait this long for a reply before counting it missed (default 2)\n"
    "  --no-collision       no push\n"
    "  --collision-at S     start of the push, s (default 1)\n"
    "  --link N             pushed link 1..7 (default 4)\n"
    "  --peak N             push force, N (default 80)\n"
    "  --first-seq N        first sendSeqCount 0..65535 (default 0)\n"
    "  --collision-bool N   the shim's --collision-bool (default 1)\n"
    "  --joint-int N        the shim's --joint-int (default 1)\n"
    "  --fault-int N        the shim's --fault-int (default 2)\n"
    "  --robot FILE         robot description (default robots/lwr4.yaml of the source tree)\n"
    "  --follow-remote      FRI command mode: follow the replies' jntPos (tauguard-fri-shim --play)\n"
    "  --help               this text\n";

double number(const std::string& opt, const std::string& v, double lo, double hi) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || !std::isfinite(x) || x < lo || x > hi) {
    throw UsageError(opt + ": '" + v + "' is not a number in " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  return x;
}
int integer(const std::string& opt, const std::string& v, int lo, int hi) {
  const double x = number(opt, v, lo, hi);
  if (x != std::floor(x)) throw UsageError(opt + ": '" + v + "' is not an integer");
  return static_cast<int>(x);
}

// A number option in lo..hi, into `to`.
void add_number(CLI::App& app, const std::string& option, double& to, double lo, double hi) {
  app.add_option_function<std::string>(option, [&to, option, lo, hi](const std::string& v) { to = number(option, v, lo, hi); });
}

// An integer option in lo..hi, into `to`.
template <class T>
void add_integer(CLI::App& app, const std::string& option, T& to, int lo, int hi) {
  app.add_option_function<std::string>(option, [&to, option, lo, hi](const std::string& v) {
    to = static_cast<T>(integer(option, v, lo, hi));
  });
}

// Fills o; false after --help. Throws UsageError for a bad command line.
bool parse_command_line(int argc, char** argv, tauguard::sim::FakeKrcOptions& o) {
  tauguard::apps::CommandLine cli("tauguard-fake-krc");
  CLI::App& app = cli.app();
  app.add_option("--address", o.address);
  add_integer(app, "--port", o.port, 1, 65535);
  add_number(app, "--duration", o.duration_s, 0.001, 86400);
  app.add_flag("--real-time", o.real_time);
  add_number(app, "--timeout", o.reply_timeout_s, 0.001, 60);
  app.add_flag_callback("--no-collision", [&] { o.collision = false; });
  add_number(app, "--collision-at", o.start_s, 0, 86400);
  add_integer(app, "--link", o.link, 1, 7);
  add_number(app, "--peak", o.peak_N, 0, 1000);
  add_integer(app, "--first-seq", o.first_seq, 0, 65535);
  add_integer(app, "--collision-bool", o.collision_bool, 1, 16);
  add_integer(app, "--joint-int", o.joint_int, 1, 16);
  add_integer(app, "--fault-int", o.fault_int, 1, 16);
  app.add_option("--robot", o.robot_file);
  app.add_flag("--follow-remote", o.follow_remote);
  return cli.parse(argc, argv);
}

}  // namespace

int main(int argc, char** argv) {
  tauguard::sim::FakeKrcOptions o;
  o.robot_file = std::string(TAUGUARD_SOURCE_DIR) + "/robots/lwr4.yaml";
  try {
    if (!parse_command_line(argc, argv, o)) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  } catch (const UsageError& e) {
    return tauguard::apps::usage_error("tauguard-fake-krc", e.what());
  }
  try {
    const tauguard::sim::FakeKrcResult r = tauguard::sim::run_fake_krc(o);
    std::printf("cycles %llu, replies %llu, missed %llu, late (> %.0f us) %llu, stale %llu, malformed %llu, "
                "mirror errors %llu\n",
                static_cast<unsigned long long>(r.cycles), static_cast<unsigned long long>(r.replies),
                static_cast<unsigned long long>(r.missed), o.late_s * 1e6, static_cast<unsigned long long>(r.late),
                static_cast<unsigned long long>(r.stale), static_cast<unsigned long long>(r.malformed),
                static_cast<unsigned long long>(r.mirror_errors));
    std::printf("reply latency: median %.1f us, 99th percentile %.1f us, max %.1f us (%.2f s wall for %.2f s simulated)\n",
                r.latency_median_s * 1e6, r.latency_p99_s * 1e6, r.latency_max_s * 1e6, r.wall_s,
                static_cast<double>(r.cycles) * o.period_s);
    if (o.follow_remote) {
      std::printf("command mode: %llu commands moved the robot, max tracking error %.4f rad\n",
                  static_cast<unsigned long long>(r.commands_moved), r.max_tracking_error_rad);
    }
    if (r.contact_cycle >= 0) std::printf("push from cycle %lld\n", static_cast<long long>(r.contact_cycle));
    if (r.flag_cycle >= 0) {
      std::printf("collision flag in the reply to cycle %lld (%.1f ms after the push starts), joint %d, fault code 0x%x\n",
                  static_cast<long long>(r.flag_cycle),
                  r.contact_cycle >= 0 ? (static_cast<double>(r.flag_cycle - r.contact_cycle) * o.period_s * 1e3) : 0.0,
                  r.flag_joint, r.flag_fault_code);
    } else {
      std::printf("no collision flag\n");
    }
    return r.missed == 0 ? 0 : 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-fake-krc: %s\n", e.what());
    return 1;
  }
}
