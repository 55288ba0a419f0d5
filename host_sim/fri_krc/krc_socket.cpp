#include "tauguard/host_sim/fri_krc/krc_socket.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace tauguard::sim {

KrcSocket::KrcSocket(const std::string& address, int port) {
  const std::string where = "UDP " + address + ":" + std::to_string(port);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  if (port <= 0 || port > 65535 || inet_pton(AF_INET, address.c_str(), &to.sin_addr) != 1) {
    throw std::runtime_error(where + ": not an IPv4 address and port");
  }
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(where + ": socket: " + std::strerror(errno));
  // connect(): send() goes there, and only the remote's datagrams are received.
  if (connect(fd_, reinterpret_cast<const sockaddr*>(&to), sizeof to) != 0) {
    const int e = errno;
    close(fd_);
    throw std::runtime_error(where + ": connect: " + std::strerror(e));
  }
}

KrcSocket::~KrcSocket() { close(fd_); }

void KrcSocket::send(const std::uint8_t* data, std::size_t size) {
  // A refused send (no remote listening yet: ICMP port unreachable) is like a lost datagram.
  (void)::send(fd_, data, size, 0);
}

long KrcSocket::receive(std::uint8_t* buffer, std::size_t capacity, double timeout_s) {
  pollfd p{fd_, POLLIN, 0};
  const int ms = static_cast<int>(std::ceil(timeout_s * 1000.0));
  for (;;) {
    const int r = poll(&p, 1, ms);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return -1;
    const ssize_t n = recv(fd_, buffer, capacity, MSG_TRUNC);
    if (n < 0) {
      if (errno == ECONNREFUSED) continue;  // an earlier send found no listener
      return -1;
    }
    return static_cast<long>(n);
  }
}

}  // namespace tauguard::sim
