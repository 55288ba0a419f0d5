// The shim's counters as text: datagrams received, answered, accepted, and rejected by
// reason (only the reasons that occurred, then the total).
#pragma once

#include <string>

#include "tauguard/hal/fri_shim/shim_processor.hpp"
#include "tauguard/hal/fri_shim/udp_server.hpp"

namespace tauguard::fri {

std::string counters_report(const ShimProcessor& p, const UdpCounters& u);

}  // namespace tauguard::fri
