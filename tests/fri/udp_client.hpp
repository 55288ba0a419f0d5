// A UDP client socket on loopback for the FRI tests: send bytes to a port, wait for one
// datagram with a generous timeout (the tests never depend on how fast it comes).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace tauguard::fri::test {

class UdpClient {
 public:
  explicit UdpClient(int port) {
    fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw std::runtime_error("socket");
    to_.sin_family = AF_INET;
    to_.sin_port = htons(static_cast<std::uint16_t>(port));
    to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  }
  ~UdpClient() { close(fd_); }
  UdpClient(const UdpClient&) = delete;
  UdpClient& operator=(const UdpClient&) = delete;

  void send(const std::uint8_t* d, std::size_t n) {
    sendto(fd_, d, n, 0, reinterpret_cast<const sockaddr*>(&to_), sizeof to_);
  }
  // The next datagram, or empty after timeout_ms.
  std::vector<std::uint8_t> receive(int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0) return {};
    std::vector<std::uint8_t> b(2048);
    const ssize_t n = recv(fd_, b.data(), b.size(), 0);
    b.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return b;
  }

 private:
  int fd_ = -1;
  sockaddr_in to_{};
};

}  // namespace tauguard::fri::test
