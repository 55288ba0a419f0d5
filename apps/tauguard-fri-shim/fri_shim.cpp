// tauguard-fri-shim: the FRI remote that runs the collision detector on the LWR's data and
// raises KRL flags in its replies (docs/fri-shim.md).
#include <atomic>
#include <csignal>
#include <cstdio>
#include <exception>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/hal/fri_shim/play_file.hpp"
#include "tauguard/hal/fri_shim/report.hpp"
#include "tauguard/apps/tauguard-fri-shim/shim_options.hpp"
#include "tauguard/hal/fri_shim/udp_server.hpp"

namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_signal(int) { g_stop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  using namespace tauguard::fri;
  ShimOptions o;
  try {
    o = parse_shim_options(argc, argv);
  } catch (const std::invalid_argument& e) {
    return tauguard::apps::usage_error("tauguard-fri-shim", e.what());
  }
  if (o.help) {
    std::fputs(shim_usage(), stdout);
    return 0;
  }
  if (!o.play_file.empty()) {
    try {
      auto table = load_play_table(o.play_file, o.play_robot, o.play_period_s, o.shim.ranges);
      table.start_tolerance_rad = static_cast<float>(o.play_start_tolerance_rad);
      std::fprintf(stderr, "tauguard-fri-shim: --play %s: %zu positions at %g s\n", o.play_file.c_str(), table.q.size(),
                   o.play_period_s);
      o.shim.play = std::make_shared<const PlayTable>(std::move(table));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tauguard-fri-shim: %s\n", e.what());
      return 2;
    }
  }
  try {
    o.shim.parameters = shim_parameters(o.shim.commanded_torque, o.calibration_file);
    ShimProcessor processor(o.shim);
    UdpServer server(o.address, o.port);
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::fprintf(stderr, "tauguard-fri-shim: listening on UDP %s:%d (tau_m from %s%s)\n", o.address.c_str(),
                 server.port(), commanded_torque_name(o.shim.commanded_torque),
                 o.shim.monitor_only ? ", monitor only: no flags are raised" : "");
    server.run(processor, g_stop,
               [&](const UdpCounters& u) { std::fprintf(stderr, "%s\n", counters_report(processor, u).c_str()); },
               o.stats_every_s);
    processor.close_log();
    std::printf("tauguard-fri-shim: stopped; %s\n", counters_report(processor, server.counters()).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-fri-shim: %s\n", e.what());
    return 1;
  }
  return 0;
}
