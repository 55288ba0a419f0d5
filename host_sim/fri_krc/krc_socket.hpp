// The fake KRC's UDP socket: it sends to the remote and waits for the reply with a timeout.
#pragma once

#include <cstdint>
#include <string>

namespace tauguard::sim {

class KrcSocket {
 public:
  // Throws std::runtime_error naming the address and port.
  KrcSocket(const std::string& address, int port);
  ~KrcSocket();
  KrcSocket(const KrcSocket&) = delete;
  KrcSocket& operator=(const KrcSocket&) = delete;

  void send(const std::uint8_t* data, std::size_t size);
  // Waits up to timeout_s for one datagram; returns its length (it may exceed capacity,
  // then only capacity bytes are stored), or -1 on timeout.
  long receive(std::uint8_t* buffer, std::size_t capacity, double timeout_s);

 private:
  int fd_ = -1;
};

}  // namespace tauguard::sim
