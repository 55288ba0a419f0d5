#include "tauguard/hal/fri_shim/udp_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace tauguard::fri {

UdpServer::UdpServer(const std::string& address, int port) {
  const std::string where = "UDP " + address + ":" + std::to_string(port);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1) {
    throw std::runtime_error(where + ": '" + address + "' is not an IPv4 address");
  }
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(where + ": socket: " + std::strerror(errno));
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const int e = errno;
    close(fd_);
    throw std::runtime_error(where + ": bind: " + std::strerror(e));
  }
  socklen_t len = sizeof a;
  getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
}

UdpServer::~UdpServer() {
  if (fd_ >= 0) close(fd_);
}

void UdpServer::run(ShimProcessor& processor, const std::atomic<bool>& stop,
                    const std::function<void(const UdpCounters&)>& tick, double tick_s) {
  // One byte more than a measurement: MSG_TRUNC reports the real length of a longer one.
  std::uint8_t buffer[kMeasurementSize + 1];
  std::uint8_t reply[kCommandSize];
  auto next_tick = std::chrono::steady_clock::now() + std::chrono::duration<double>(tick_s);
  while (!stop.load(std::memory_order_relaxed)) {
    pollfd p{fd_, POLLIN, 0};
    const int ready = poll(&p, 1, 50);  // 50 ms: how long a stop request may wait
    if (ready < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    while (ready > 0) {
      sockaddr_in from{};
      socklen_t from_len = sizeof from;
      const ssize_t n = recvfrom(fd_, buffer, sizeof buffer, MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &from_len);
      if (n < 0) break;  // EAGAIN: drained (or a transient error: poll again)
      ++counters_.received;
      // A longer datagram was cut to the buffer (n is its real length): 917 bytes are
      // enough to reject it as oversized, and the codec never reads past what it is given.
      const auto size = static_cast<std::size_t>(n) > sizeof buffer ? sizeof buffer : static_cast<std::size_t>(n);
      const ProcessOutcome o = processor.process(buffer, size, reply);
      if (o.reply) {
        if (sendto(fd_, reply, sizeof reply, 0, reinterpret_cast<const sockaddr*>(&from), from_len) ==
            static_cast<ssize_t>(sizeof reply)) {
          ++counters_.sent;
        } else {
          ++counters_.send_errors;
        }
      }
    }
    if (tick && tick_s > 0 && std::chrono::steady_clock::now() >= next_tick) {
      tick(counters_);
      next_tick += std::chrono::duration<double>(tick_s);
    }
  }
}

}  // namespace tauguard::fri
