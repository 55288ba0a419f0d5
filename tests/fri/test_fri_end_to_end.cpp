// End to end over UDP loopback: the fake KRC runs the simulated LWR and pushes on link 4;
// the shim (its real UDP server, in a thread) detects it; the fake KRC sees the collision
// flag in the reply to the very cycle in which the shim's detector declared it, and stops.
// Timing is reported, never asserted: replies are waited for with a generous timeout.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <thread>

#include "fri_krc/fake_krc.hpp"
#include "report.hpp"
#include "udp_server.hpp"

namespace tauguard::fri {
namespace {

struct ShimThread {
  explicit ShimThread(const ShimConfig& c) : processor(c), server("127.0.0.1", 0) {
    thread = std::thread([this] { server.run(processor, stop); });
  }
  ~ShimThread() {
    stop = true;
    thread.join();
    std::printf("shim: %s\n", counters_report(processor, server.counters()).c_str());
  }
  ShimProcessor processor;
  UdpServer server;
  std::atomic<bool> stop{false};
  std::thread thread;
};

sim::FakeKrcOptions krc_options(int port, const ShimConfig& c) {
  sim::FakeKrcOptions o;
  o.robot_file = std::string(TAUGUARD_SOURCE_DIR) + "/robots/lwr4.yaml";
  o.port = port;
  o.duration_s = 1.2;
  o.first_seq = 65000;  // the counter wraps during the run
  o.start_s = 0.6;
  o.link = 4;
  o.point = Eigen::Vector3d(0.0, 0.0, 0.0);
  o.peak_N = 80.0;
  o.reply_timeout_s = 5.0;  // generous: a loaded machine is slow, not wrong
  o.collision_bool = c.collision_bool;
  o.joint_int = c.joint_int;
  o.fault_int = c.fault_code_int;
  return o;
}

void report(const sim::FakeKrcResult& r) {
  std::printf("fake KRC: %llu cycles, %llu replies, %llu late (> 1 ms); latency median %.0f us, p99 %.0f us, max %.0f us; "
              "push from cycle %lld, flag at cycle %lld (joint %d)\n",
              static_cast<unsigned long long>(r.cycles), static_cast<unsigned long long>(r.replies),
              static_cast<unsigned long long>(r.late), r.latency_median_s * 1e6, r.latency_p99_s * 1e6,
              r.latency_max_s * 1e6, static_cast<long long>(r.contact_cycle), static_cast<long long>(r.flag_cycle),
              r.flag_joint);
}

TEST(FriEndToEnd, PushOnTheSimulatedLwrRaisesTheKrlFlagInTheDetectionCycle) {
  ShimConfig c;
  c.parameters = shim_parameters(CommandedTorque::kSensor, "");
  c.collision_bool = 5;
  c.joint_int = 3;
  c.fault_code_int = 4;
  ShimThread shim(c);
  const sim::FakeKrcResult r = sim::run_fake_krc(krc_options(shim.server.port(), c));
  report(r);
  EXPECT_EQ(r.cycles, 1200u);
  EXPECT_EQ(r.missed, 0u);
  EXPECT_EQ(r.replies, r.cycles);
  EXPECT_EQ(r.malformed, 0u);
  EXPECT_EQ(r.stale, 0u);
  EXPECT_EQ(r.mirror_errors, 0u);
  EXPECT_EQ(r.contact_cycle, 601);  // the ramp starts from zero at 0.6 s
  ASSERT_GE(r.flag_cycle, r.contact_cycle) << "flag before the push: a false alarm";
  EXPECT_LT(r.flag_cycle, r.contact_cycle + 100);
  // The shim's detector counts one cycle per accepted datagram, from 1: the flag is in the
  // reply to the datagram of its detection cycle, not a cycle later.
  const auto& out = shim.processor.detector_output();
  ASSERT_TRUE(out.detected);
  EXPECT_EQ(static_cast<std::int64_t>(out.first_detection_cycle), r.flag_cycle + 1);
  EXPECT_GE(r.flag_joint, 1);
  EXPECT_LE(r.flag_joint, 4);  // a push on link 4 shows on joints 1..4 only
  EXPECT_EQ(r.flag_fault_code, 0u);
  EXPECT_EQ(shim.processor.counters().rejected(), 0u);
}

TEST(FriEndToEnd, NoPushNoFlag) {
  ShimConfig c;
  c.parameters = shim_parameters(CommandedTorque::kSensor, "");
  ShimThread shim(c);
  sim::FakeKrcOptions o = krc_options(shim.server.port(), c);
  o.collision = false;
  o.duration_s = 0.8;
  const sim::FakeKrcResult r = sim::run_fake_krc(o);
  report(r);
  EXPECT_EQ(r.replies, 800u);
  EXPECT_EQ(r.flag_cycle, -1);
  EXPECT_EQ(r.max_fault_code, 0u);
  EXPECT_FALSE(shim.processor.detector_output().detected);
}

}  // namespace
}  // namespace tauguard::fri
