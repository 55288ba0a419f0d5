// Instantiates the header-only CAN templates (the joint bus into the fixed-point detector's
// Input, the stop output) over a statically allocated channel, and the telemetry ring
// (hal/telemetry/ring_sink.hpp), so that the MCU check (check_can_mcu.cmake) compiles them
// for the Cortex-M4 like the .cpp files of hal/can/.
#include <cstdint>

#include "tauguard/hal/can/can_joint_bus.hpp"
#include "tauguard/hal/can/can_stop_output.hpp"
#include "tauguard/firmware/detector/arith.hpp"
#include "tauguard/firmware/detector/io.hpp"
#include "tauguard/hal/interfaces/telemetry_sink.hpp"
#include "tauguard/hal/telemetry/ring_sink.hpp"

namespace tauguard::hal::can {
namespace {

// A fixed ring of frames: what a CAN controller's mailbox driver would look like.
struct RingChannel {
  CanFrame slot[32];
  unsigned head = 0, tail = 0;
  bool send(const CanFrame& f) {
    if (head - tail == 32) return false;
    slot[head++ % 32] = f;
    return true;
  }
  bool receive(CanFrame& f) {
    if (head == tail) return false;
    f = slot[tail++ % 32];
    return true;
  }
};

constexpr ReceiverConfig kConfig = {7, {0x5101, 0x5202, 0x5303, 0x5404, 0x5505, 0x5606, 0x5707, 0}, 400};
RingChannel channel;
CanJointBus<RingChannel> joint_bus(channel, kConfig, 0xC0DE);
CanStopOutput<RingChannel> stop(channel, 0xC0DE);

struct BusRecord {
  std::uint32_t cycle, code;
};
RingSink<BusRecord, 64> telemetry;
static_assert(TelemetrySink<RingSink<BusRecord, 64>, BusRecord>);

}  // namespace

std::uint32_t mcu_check_cycle(std::uint32_t cycle, std::uint64_t now_us, detector::Input<detector::FixedArith, 7>& in,
                              bool assert_stop) {
  joint_bus.start_cycle(cycle, now_us);
  const std::uint32_t code = joint_bus.read(in);
  if (assert_stop) {
    StopReason r;
    r.hal_fault = code;
    stop.assert_stop(r);
  }
  stop.broadcast(cycle);
  telemetry.publish(BusRecord{cycle, code});
  return code;
}

}  // namespace tauguard::hal::can
