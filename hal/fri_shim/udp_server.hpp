// The FRI shim's socket: a UDP server that receives measurement datagrams, hands each to
// the ShimProcessor and sends its reply at once to the datagram's source address. It drains
// everything queued before it waits again, so a flood is answered datagram by datagram and
// never blocks the loop; the wait has a short timeout so that a stop request is seen.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "tauguard/hal/fri_shim/shim_processor.hpp"

namespace tauguard::fri {

struct UdpCounters {
  std::uint64_t received = 0;
  std::uint64_t sent = 0;
  std::uint64_t send_errors = 0;
};

class UdpServer {
 public:
  // Binds address:port (port 0: any free port, see port()). Throws std::runtime_error
  // naming the address, the port and the system's reason.
  UdpServer(const std::string& address, int port);
  ~UdpServer();
  UdpServer(const UdpServer&) = delete;
  UdpServer& operator=(const UdpServer&) = delete;

  int port() const { return port_; }

  // Serves until `stop` is true. `tick` (if set) is called about every tick_s seconds of wall
  // time with the counters, for periodic reports.
  void run(ShimProcessor& processor, const std::atomic<bool>& stop,
           const std::function<void(const UdpCounters&)>& tick = {}, double tick_s = 0);

  const UdpCounters& counters() const { return counters_; }

 private:
  int fd_ = -1;
  int port_ = 0;
  UdpCounters counters_;
};

}  // namespace tauguard::fri
