// The shim's UDP server over loopback: replies reach the sender, malformed datagrams and a
// flood are counted and rejected without stalling the loop, and a stop request ends it.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "tauguard/hal/fri/little_endian.hpp"
#include "fri_resting_arm.hpp"
#include "udp_client.hpp"
#include "tauguard/hal/fri_shim/udp_server.hpp"

namespace tauguard::fri {
namespace {

constexpr int kGenerousMs = 5000;  // a loaded CI machine may be slow; the test never relies on speed

TEST(FriShimSocket, RepliesAndRejectsOverLoopback) {
  ShimConfig c;
  c.parameters = shim_parameters(CommandedTorque::kSensor, "");
  ShimProcessor processor(c);
  UdpServer server("127.0.0.1", 0);
  ASSERT_GT(server.port(), 0);
  std::atomic<bool> stop{false};
  std::thread serving([&] { server.run(processor, stop); });
  struct Joiner {  // stops the server however the test ends
    std::atomic<bool>& stop;
    std::thread& t;
    ~Joiner() {
      stop = true;
      if (t.joinable()) t.join();
    }
  } joiner{stop, serving};

  test::UdpClient client(server.port());
  test::RestingArm arm;
  // Framing errors: no reply; the good datagram right after is answered.
  auto good = arm.bytes(1);
  client.send(good.data(), 300);
  auto wrong_id = good;
  store_u16(wrong_id.data() + off::kDatagramId, kCommandId);
  client.send(wrong_id.data(), wrong_id.size());
  client.send(good.data(), good.size());
  auto r = client.receive(kGenerousMs);
  ASSERT_EQ(r.size(), kCommandSize);
  Command cmd;
  ASSERT_TRUE(parse_command(r.data(), r.size(), cmd).ok());
  EXPECT_EQ(cmd.head.refl_seq, 1);

  // A burst: 300 junk datagrams of every size, then the next good one.
  std::vector<std::uint8_t> junk(1400, 0xA5);
  for (int i = 0; i < 300; ++i) client.send(junk.data(), static_cast<std::size_t>(i * 4) % 1400);
  // The kernel may drop datagrams of a burst when the socket's buffer is full (that is UDP,
  // and a real flood does it too): the good one is re-sent until answered. A re-send of a
  // datagram the server did receive would be counted as a repeat, and is allowed for.
  auto next = arm.bytes(2);
  int sends = 0;
  do {
    client.send(next.data(), next.size());
    ++sends;
    r = client.receive(sends < 20 ? 250 : kGenerousMs);
  } while (r.empty() && sends < 21);
  ASSERT_EQ(r.size(), kCommandSize);
  ASSERT_TRUE(parse_command(r.data(), r.size(), cmd).ok());
  EXPECT_EQ(cmd.head.refl_seq, 2);

  // Content error (infinite torque): answered, the fault latched in the flags.
  auto inf = arm.bytes(3);
  store_f32(inf.data() + off::kMsrJntTrq + 12, std::numeric_limits<float>::infinity());
  client.send(inf.data(), inf.size());
  do {  // skip late replies to re-sends of datagram 2
    r = client.receive(kGenerousMs);
    ASSERT_TRUE(parse_command(r.data(), r.size(), cmd).ok());
  } while (cmd.head.refl_seq == 2);
  EXPECT_EQ(cmd.head.refl_seq, 3);
  EXPECT_TRUE(krl_bool(cmd.krl, c.stop_bool));
  EXPECT_EQ(static_cast<std::uint32_t>(krl_int(cmd.krl, c.fault_code_int)) & kShimFaultContent, kShimFaultContent);

  stop = true;
  serving.join();  // returns within the loop's 50 ms poll
  // Replies to re-sends that arrived after we stopped waiting stay in the client's queue.
  const RejectionCounters& k = processor.counters();
  EXPECT_EQ(k.accepted, 2u);
  EXPECT_EQ(k.of(Rejection::kNonFinite), 1u);
  EXPECT_GE(k.of(Rejection::kWrongDatagramId), 1u);  // ours, and the 916-byte junk if it got through
  // Every received datagram was classified; the kernel may have dropped some of the burst.
  EXPECT_EQ(server.counters().received, k.accepted + k.rejected());
  EXPECT_GE(k.of(Rejection::kTruncated) + k.of(Rejection::kOversized), 1u);
  EXPECT_EQ(server.counters().sent, 3u + k.of(Rejection::kSequenceRepeat));
}

TEST(FriShimSocket, BindErrorNamesTheAddress) {
  try {
    UdpServer s("300.1.2.3", 49938);
    FAIL() << "bound to an impossible address";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("300.1.2.3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tauguard::fri
