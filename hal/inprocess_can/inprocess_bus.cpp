#include "tauguard/hal/inprocess_can/inprocess_bus.hpp"

#include "tauguard/hal/socketcan/linux_can_frame.hpp"

namespace tauguard::hal::inprocess {

bool InProcessEndpoint::send(const can::CanFrame& frame) {
  if (bus_off_) return false;
  ++sent_;
  bus_.transmit(this, socketcan::to_linux(frame));
  return true;
}

bool InProcessEndpoint::receive(can::CanFrame& frame) {
  while (true) {
    if (overflowed_) {  // reported before the frames that came after the loss
      overflowed_ = false;
      return socketcan::from_linux(socketcan::error_to_linux(can::kCanErrorRxOverflow), bus_.now_us(), frame);
    }
    if (queue_.empty()) return false;
    const Stamped s = queue_.front();
    queue_.pop_front();
    if (socketcan::from_linux(s.frame, s.timestamp_us, frame)) return true;
  }
}

void InProcessEndpoint::deliver(const can_frame& k, std::uint64_t timestamp_us) {
  const bool error = (k.can_id & CAN_ERR_FLAG) != 0;
  if (error ? !socketcan::error_mask_accepts(error_mask_, k.can_id) : !socketcan::filter_accepts(filters_, k.can_id)) {
    return;
  }
  if (queue_.size() >= depth_) {
    ++dropped_;
    overflowed_ = true;
    return;
  }
  queue_.push_back({k, timestamp_us});
}

InProcessEndpoint& InProcessBus::attach(std::vector<can_filter> filters, can_err_mask_t error_mask,
                                        std::size_t queue_depth) {
  nodes_.push_back(std::unique_ptr<InProcessEndpoint>(
      new InProcessEndpoint(*this, std::move(filters), error_mask, queue_depth)));
  return *nodes_.back();
}

void InProcessBus::raise_error(std::uint32_t can_error_bits) {
  const can_frame k = socketcan::error_to_linux(can_error_bits);
  for (auto& n : nodes_) n->deliver(k, clock_.now_us());
}

void InProcessBus::transmit(const InProcessEndpoint* from, const can_frame& k) {
  for (auto& n : nodes_) {
    if (n.get() != from) n->deliver(k, clock_.now_us());  // a socket does not hear itself
  }
}

}  // namespace tauguard::hal::inprocess
