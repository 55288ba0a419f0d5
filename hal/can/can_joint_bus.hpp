// The CAN joint bus: the JointBus (hal/interfaces/joint_bus.hpp) of the safety
// co-processor over any CanChannel. start_cycle() sends the cycle's sync; read(), at the
// cycle's deadline, takes every frame the channel holds through the CycleReceiver and
// fills the detector's Input with the checked sample and the fault code.
#pragma once

#include <cstdint>

#include "tauguard/hal/can/can_channel.hpp"
#include "tauguard/hal/can/cycle_receiver.hpp"
#include "tauguard/hal/can/detector_input.hpp"
#include "tauguard/hal/can/protocol.hpp"

namespace tauguard::hal::can {

template <CanChannel Channel>
class CanJointBus {
 public:
  CanJointBus(Channel& channel, const ReceiverConfig& config, std::uint16_t own_address)
      : channel_(channel), receiver_(config), own_address_(own_address) {}

  // The sync of `cycle`, sent at `now_us`. A sync the channel refuses is a bus fault of
  // this cycle (the modules will not answer it either).
  void start_cycle(std::uint32_t cycle, std::uint64_t now_us) {
    receiver_.begin_cycle(cycle, now_us);
    if (!channel_.send(encode_sync(cycle, own_address_))) {
      CanFrame err;
      err.error = kCanErrorOther;
      receiver_.accept(err);
    }
  }

  template <class InputT>
  std::uint32_t read(InputT& in) {
    CanFrame f;
    while (channel_.receive(f)) receiver_.accept(f);
    JointSample sample;
    const std::uint32_t code = receiver_.end_cycle(sample);
    fill_input(sample, code, in);
    return code;
  }

  const CycleReceiver& receiver() const { return receiver_; }

 private:
  Channel& channel_;
  CycleReceiver receiver_;
  std::uint16_t own_address_;
};

}  // namespace tauguard::hal::can
