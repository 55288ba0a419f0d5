#include "tauguard/hal/socketcan/socketcan_channel.hpp"

#include <fcntl.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#include <linux/can/raw.h>

#include <cerrno>
#include <cstring>

#include "tauguard/hal/socketcan/linux_can_frame.hpp"

namespace tauguard::hal::socketcan {
namespace {

std::string errno_text(const char* step) { return std::string(step) + ": " + std::strerror(errno); }

std::uint64_t clock_us(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000u + static_cast<std::uint64_t>(ts.tv_nsec) / 1000u;
}

}  // namespace

std::uint64_t monotonic_now_us() { return clock_us(CLOCK_MONOTONIC); }

bool socketcan_supported(std::string& why) {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) {
    why = errno_text("socket(PF_CAN, SOCK_RAW, CAN_RAW)");
    return false;
  }
  ::close(fd);
  why.clear();
  return true;
}

std::unique_ptr<SocketCanChannel> SocketCanChannel::open(const SocketCanOptions& o, std::string& error) {
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    error = errno_text("socket(PF_CAN, SOCK_RAW, CAN_RAW)");
    return nullptr;
  }
  auto fail = [&](const std::string& what) {
    error = what;
    ::close(fd);
    return std::unique_ptr<SocketCanChannel>();
  };
  const unsigned index = if_nametoindex(o.interface.c_str());
  if (index == 0) return fail(errno_text(("interface '" + o.interface + "'").c_str()));
  const socklen_t filter_bytes = static_cast<socklen_t>(o.filters.size() * sizeof(can_filter));
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, o.filters.empty() ? nullptr : o.filters.data(), filter_bytes) < 0) {
    return fail(errno_text("setsockopt(CAN_RAW_FILTER)"));
  }
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &o.error_mask, sizeof o.error_mask) < 0) {
    return fail(errno_text("setsockopt(CAN_RAW_ERR_FILTER)"));
  }
  const int own = o.receive_own ? 1 : 0;
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &own, sizeof own) < 0) {
    return fail(errno_text("setsockopt(CAN_RAW_RECV_OWN_MSGS)"));
  }
  const int on = 1;
  if (setsockopt(fd, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on) < 0) return fail(errno_text("setsockopt(SO_TIMESTAMP)"));
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    return fail(errno_text(("bind to '" + o.interface + "'").c_str()));
  }
  return std::unique_ptr<SocketCanChannel>(new SocketCanChannel(fd));
}

SocketCanChannel::~SocketCanChannel() { ::close(fd_); }

bool SocketCanChannel::send(const can::CanFrame& frame) {
  const can_frame k = to_linux(frame);
  const ssize_t n = ::send(fd_, &k, sizeof k, MSG_DONTWAIT);
  if (n != static_cast<ssize_t>(sizeof k)) {
    ++send_failures_;
    return false;
  }
  return true;
}

bool SocketCanChannel::receive(can::CanFrame& frame) {
  for (;;) {
    can_frame k{};
    iovec iov{&k, sizeof k};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timeval))];
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    const ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
    if (n < 0) return false;  // EAGAIN: nothing waiting (other errors: the same to the caller)
    if (n != static_cast<ssize_t>(sizeof k)) continue;  // not a classic frame (CAN FD is not enabled)
    // The kernel stamps with CLOCK_REALTIME; move the stamp onto CLOCK_MONOTONIC.
    std::uint64_t stamp = monotonic_now_us();
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMP) {
        timeval tv{};
        std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
        const std::uint64_t rt = static_cast<std::uint64_t>(tv.tv_sec) * 1000000u + static_cast<std::uint64_t>(tv.tv_usec);
        const std::uint64_t now_rt = clock_us(CLOCK_REALTIME);
        const std::uint64_t age = now_rt > rt ? now_rt - rt : 0;  // 0 if the wall clock was stepped back
        stamp = age < stamp ? stamp - age : 0;
      }
    }
    if (from_linux(k, stamp, frame)) return true;
    ++dropped_foreign_;
  }
}

}  // namespace tauguard::hal::socketcan
