// An in-process CAN bus for tests and host_sim. Every endpoint is a node with its own
// receive queue, receive filters and error mask, like a raw CAN socket: a frame sent by one
// endpoint is converted to the kernel's struct can_frame, offered to every other endpoint,
// filtered by the kernel's rule and stamped with the bus clock (hal/socketcan/
// linux_can_frame.hpp: the SocketCAN backend's own code), and converted back on receive.
// A full receive queue drops the frame and reports an overflow error frame, as the kernel
// does. Single-threaded: the simulation calls send and receive in turn.
#pragma once

#include <linux/can.h>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "tauguard/hal/can/can_frame.hpp"
#include "tauguard/hal/inprocess_can/sim_clock.hpp"

namespace tauguard::hal::inprocess {

class InProcessBus;

class InProcessEndpoint {
 public:
  bool send(const can::CanFrame& frame);  // false: this node is bus-off (set_bus_off)
  bool receive(can::CanFrame& frame);     // false: nothing waiting

  std::size_t pending() const { return queue_.size(); }
  std::uint64_t frames_sent() const { return sent_; }
  std::uint64_t frames_dropped() const { return dropped_; }  // receive queue overflows
  void set_bus_off(bool off) { bus_off_ = off; }

 private:
  friend class InProcessBus;
  struct Stamped {
    can_frame frame;
    std::uint64_t timestamp_us;
  };
  InProcessEndpoint(InProcessBus& bus, std::vector<can_filter> filters, can_err_mask_t error_mask, std::size_t depth)
      : bus_(bus), filters_(std::move(filters)), error_mask_(error_mask), depth_(depth) {}
  void deliver(const can_frame& k, std::uint64_t timestamp_us);

  InProcessBus& bus_;
  std::vector<can_filter> filters_;
  can_err_mask_t error_mask_;
  std::size_t depth_;
  std::deque<Stamped> queue_;
  bool overflowed_ = false;
  bool bus_off_ = false;
  std::uint64_t sent_ = 0, dropped_ = 0;
};

class InProcessBus {
 public:
  static constexpr std::size_t kDefaultQueueDepth = 64;

  explicit InProcessBus(const SimClock& clock) : clock_(clock) {}

  // A new node; the reference stays valid for the bus's lifetime.
  InProcessEndpoint& attach(std::vector<can_filter> filters, can_err_mask_t error_mask = CAN_ERR_MASK,
                            std::size_t queue_depth = kDefaultQueueDepth);

  // What a controller would report to every node: an error frame (can::CanErrorBits).
  void raise_error(std::uint32_t can_error_bits);

  std::uint64_t now_us() const { return clock_.now_us(); }

 private:
  friend class InProcessEndpoint;
  void transmit(const InProcessEndpoint* from, const can_frame& k);

  const SimClock& clock_;
  std::vector<std::unique_ptr<InProcessEndpoint>> nodes_;
};

}  // namespace tauguard::hal::inprocess
