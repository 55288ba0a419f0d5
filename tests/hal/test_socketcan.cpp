// The SocketCAN backend against the kernel. Needs AF_CAN and a virtual CAN interface
// vcan0 (modprobe vcan; ip link add dev vcan0 type vcan; ip link set up vcan0); without
// them it skips and says which is missing. What does not need the kernel (the frame path,
// the filters) is tested on the in-process bus (test_can_bus.cpp).
#include <gtest/gtest.h>

#include <net/if.h>

#include <chrono>
#include <string>
#include <thread>

#include "tauguard/hal/can/protocol.hpp"
#include "tauguard/hal/socketcan/linux_can_frame.hpp"
#include "tauguard/hal/socketcan/socketcan_channel.hpp"

namespace tauguard::hal::socketcan {
namespace {

constexpr const char* kInterface = "vcan0";

// Empty when the kernel can run the test, else why not.
std::string why_no_vcan() {
  std::string why;
  if (!socketcan_supported(why)) {
    return "this kernel has no SocketCAN (AF_CAN): " + why + "; the CAN path is covered by test_can_bus on the in-process bus";
  }
  if (if_nametoindex(kInterface) == 0) {
    return std::string("AF_CAN works but there is no ") + kInterface +
           " (modprobe vcan; ip link add dev vcan0 type vcan; ip link set up vcan0)";
  }
  return "";
}

bool receive_within(SocketCanChannel& ch, can::CanFrame& f, int ms) {
  for (int i = 0; i < ms; ++i) {
    if (ch.receive(f)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

TEST(SocketCan, OpenFailsWithAClearMessageWithoutTheInterface) {
  std::string error;
  SocketCanOptions o;
  o.interface = "tauguard-no-such-can";
  EXPECT_EQ(SocketCanChannel::open(o, error), nullptr);
  // Either the socket itself (no AF_CAN) or the interface name is named.
  EXPECT_TRUE(error.find("socket(PF_CAN") != std::string::npos || error.find("tauguard-no-such-can") != std::string::npos)
      << error;
}

TEST(SocketCan, LoopbackOnVcanWithFiltersAndTimeStamps) {
  const std::string why = why_no_vcan();
  if (!why.empty()) GTEST_SKIP() << why;
  std::string error;
  SocketCanOptions mo{kInterface, module_filters()};
  SocketCanOptions co{kInterface, coprocessor_filters()};
  auto module = SocketCanChannel::open(mo, error);
  ASSERT_NE(module, nullptr) << error;
  auto coprocessor = SocketCanChannel::open(co, error);
  ASSERT_NE(coprocessor, nullptr) << error;

  const std::uint64_t before = monotonic_now_us();
  ASSERT_TRUE(coprocessor->send(can::encode_sync(5, 0xC0DE)));
  can::CanFrame got;
  ASSERT_TRUE(receive_within(*module, got, 500));
  EXPECT_EQ(got.id, can::kIdSync);
  EXPECT_TRUE(can::crc_matches(got, 0xC0DE));
  EXPECT_GE(got.timestamp_us + 1000, before);  // within a millisecond of clock conversion
  EXPECT_LE(got.timestamp_us, monotonic_now_us() + 1000);
  EXPECT_FALSE(coprocessor->receive(got));  // the sync is not a joint frame, and not its own

  can::CanFrame other;
  other.id = 0x200;
  other.dlc = 2;
  ASSERT_TRUE(module->send(other));  // filtered out at the co-processor
  ASSERT_TRUE(module->send(can::encode_position(1, 5, {99, 0}, 0x1A02)));
  ASSERT_TRUE(receive_within(*coprocessor, got, 500));
  EXPECT_EQ(got.id, can::position_id(1));
  EXPECT_EQ(can::decode_position(got).q, 99);
  EXPECT_FALSE(coprocessor->receive(got));
}

}  // namespace
}  // namespace tauguard::hal::socketcan
