// The shim's counters as text: datagrams received, answered, accepted, and rejected by
// reason (only the reasons that occurred, then the total).
#pragma once

#include <string>

#include "shim_processor.hpp"
#include "udp_server.hpp"

namespace tauguard::fri {

std::string counters_report(const ShimProcessor& p, const UdpCounters& u);

}  // namespace tauguard::fri
