#include "tauguard/hal/fri_shim/report.hpp"

#include <cstdio>

namespace tauguard::fri {

std::string counters_report(const ShimProcessor& p, const UdpCounters& u) {
  const RejectionCounters& c = p.counters();
  std::string s = "received " + std::to_string(u.received) + ", answered " + std::to_string(u.sent) +
                  (u.send_errors ? " (" + std::to_string(u.send_errors) + " send errors)" : "") + ", accepted " +
                  std::to_string(c.accepted) + ", rejected " + std::to_string(c.rejected()) + ", lost " +
                  std::to_string(p.lost());
  for (int i = 1; i < kNumRejections; ++i) {
    if (c.count[i] != 0) s += "\n  " + std::string(rejection_name(static_cast<Rejection>(i))) + ": " + std::to_string(c.count[i]);
  }
  const auto& out = p.detector_output();
  s += "\n  detector: " + std::to_string(out.cycle) + " cycles, " + (out.detected ? "collision detected at cycle " +
       std::to_string(out.first_detection_cycle) : std::string("no collision")) +
       ", latched faults 0x" + [&] {
         char b[16];
         std::snprintf(b, sizeof b, "%x", static_cast<unsigned>(out.latched_faults));
         return std::string(b);
       }();
  if (p.config().play) {
    s += "\n  play: " + std::string(play_state_name(p.play_state())) + ", " + std::to_string(p.played()) + " of " +
         std::to_string(p.config().play->q.size()) + " positions commanded (" + p.config().play->file + ")";
  }
  return s;
}

}  // namespace tauguard::fri
