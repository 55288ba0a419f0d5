// A Linux raw CAN socket (PF_CAN, SOCK_RAW, CAN_RAW) as a CanChannel: non-blocking, with
// the kernel's receive filters, error frames and reception time stamps (SO_TIMESTAMP,
// moved onto CLOCK_MONOTONIC so that they compare with the cycle schedule).
#pragma once

#include <linux/can.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tauguard/hal/can/can_frame.hpp"

namespace tauguard::hal::socketcan {

struct SocketCanOptions {
  std::string interface;               // e.g. "can0", "vcan0"
  std::vector<can_filter> filters;     // receive filters (linux_can_frame.hpp has the protocol's)
  can_err_mask_t error_mask = CAN_ERR_MASK;  // error classes delivered as error frames
  bool receive_own = false;            // CAN_RAW_RECV_OWN_MSGS
};

// Whether this kernel can open a raw CAN socket at all; `why` says what failed.
bool socketcan_supported(std::string& why);

// Microseconds of CLOCK_MONOTONIC (the time base of the frames' time stamps).
std::uint64_t monotonic_now_us();

class SocketCanChannel {
 public:
  // nullptr and `error` naming the step (socket, interface, setsockopt, bind) on failure.
  static std::unique_ptr<SocketCanChannel> open(const SocketCanOptions& options, std::string& error);
  ~SocketCanChannel();
  SocketCanChannel(const SocketCanChannel&) = delete;
  SocketCanChannel& operator=(const SocketCanChannel&) = delete;

  bool send(const can::CanFrame& frame);  // false: the queue is full (EAGAIN/ENOBUFS) or an error
  bool receive(can::CanFrame& frame);     // false: nothing waiting

  std::uint64_t send_failures() const { return send_failures_; }
  std::uint64_t dropped_foreign() const { return dropped_foreign_; }  // extended / remote frames

 private:
  explicit SocketCanChannel(int fd) : fd_(fd) {}
  int fd_;
  std::uint64_t send_failures_ = 0, dropped_foreign_ = 0;
};

}  // namespace tauguard::hal::socketcan
