// End to end over UDP loopback: the fake KRC runs the simulated LWR and pushes on link 4;
// the shim (its real UDP server, in a thread) detects it; the fake KRC sees the collision
// flag in the reply to the very cycle in which the shim's detector declared it, and stops.
// Timing is reported, never asserted: replies are waited for with a generous timeout.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <thread>

#include "tauguard/host_sim/fri_krc/fake_krc.hpp"
#include "tauguard/hal/fri_shim/play_file.hpp"
#include "tauguard/hal/fri_shim/report.hpp"
#include "tauguard/hal/fri_shim/udp_server.hpp"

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

// --play: the shim commands a trajectory file in FRI command mode and the fake KRC's
// controller follows it; the detector keeps watching, and its flag stops the play.
// The trajectory goes from the fake KRC's start out and back in 1.2 s.
// Each test writes its own files: ctest runs the tests of this suite in parallel processes.
std::string play_file(const std::string& name, double offset_joint1) {
  const std::string path = std::string(::testing::TempDir()) + name;
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fprintf(f,
               "format: tauguard-trajectory-1\nrobot: lwr4\nkind: via_points\nvia_points:\n  t_s: [0, 0.6, 1.2]\n  q_rad:\n"
               "    - [%g, 0.15, %g]\n    - [0.6, 0.7, 0.6]\n    - [0, -0.1, 0]\n    - [-1.2, -1.1, -1.2]\n"
               "    - [0, 0.05, 0]\n    - [0.5, 0.55, 0.5]\n    - [0, 0.05, 0]\n",
               offset_joint1, offset_joint1);
  std::fclose(f);
  return path;
}

ShimConfig play_config(const std::string& file) {
  ShimConfig c;
  c.parameters = shim_parameters(CommandedTorque::kSensor, "");
  c.play = std::make_shared<const PlayTable>(
      load_play_table(file, std::string(TAUGUARD_SOURCE_DIR) + "/robots/lwr4.yaml", 1e-3, c.ranges));
  return c;
}

TEST(FriEndToEnd, PlayCommandsTheTrajectoryInCommandMode) {
  const ShimConfig c = play_config(play_file("play-commands.yaml", 0.0));
  ASSERT_EQ(c.play->q.size(), 1201u);
  sim::FakeKrcResult r;
  {
    ShimThread shim(c);
    sim::FakeKrcOptions o = krc_options(shim.server.port(), c);
    o.follow_remote = true;
    o.collision = false;
    o.duration_s = 1.5;
    r = sim::run_fake_krc(o);
    report(r);
    EXPECT_EQ(shim.processor.play_state(), PlayState::kDone);
    EXPECT_EQ(shim.processor.played(), 1201u);
    EXPECT_FALSE(shim.processor.detector_output().detected);
  }
  EXPECT_EQ(r.replies, 1500u);
  EXPECT_GT(r.commands_moved, 1100u);   // a new position nearly every cycle of the 1.2 s
  EXPECT_LT(r.max_tracking_error_rad, 0.05);
  EXPECT_GT(r.max_tracking_error_rad, 0.0);
  // Back at the start after the out-and-back, within the PD's settling.
  const double start[7] = {0, 0.6, 0, -1.2, 0, 0.5, 0};
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(r.q_end[j], start[j], 0.01) << "joint " << j + 1;
  std::printf("play: max tracking error %.4f rad, %llu moving commands\n", r.max_tracking_error_rad,
              static_cast<unsigned long long>(r.commands_moved));
}

TEST(FriEndToEnd, PlayStopsAtTheFlagAndNeverStartsAwayFromItsStart) {
  {
    const ShimConfig c = play_config(play_file("play-stops.yaml", 0.0));
    ShimThread shim(c);
    sim::FakeKrcOptions o = krc_options(shim.server.port(), c);
    o.follow_remote = true;
    o.duration_s = 1.2;
    o.start_s = 0.4;  // the push, while the trajectory moves out
    const sim::FakeKrcResult r = sim::run_fake_krc(o);
    report(r);
    ASSERT_GE(r.flag_cycle, r.contact_cycle);
    EXPECT_EQ(shim.processor.play_state(), PlayState::kStopped);
    // The last position commanded is the one of the detection cycle's datagram.
    EXPECT_EQ(static_cast<std::int64_t>(shim.processor.played()), r.flag_cycle);
  }
  {
    // 0.1 rad away on joint 1: the shim waits (mirrors) and never moves the robot.
    const ShimConfig c = play_config(play_file("away.yaml", 0.1));
    ShimThread shim(c);
    sim::FakeKrcOptions o = krc_options(shim.server.port(), c);
    o.follow_remote = true;
    o.collision = false;
    o.duration_s = 0.3;
    const sim::FakeKrcResult r = sim::run_fake_krc(o);
    EXPECT_EQ(shim.processor.play_state(), PlayState::kWaiting);
    EXPECT_EQ(shim.processor.played(), 0u);
    EXPECT_EQ(r.commands_moved, 0u);
    EXPECT_EQ(r.replies, 300u);
  }
  // A trajectory outside the joint ranges is refused when it is read, naming the sample.
  const std::string path = std::string(::testing::TempDir()) + "outside.yaml";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fprintf(f, "format: tauguard-trajectory-1\nrobot: lwr4\nkind: via_points\nvia_points:\n  t_s: [0, 1]\n  q_rad:\n"
                  "    - [0, 0]\n    - [0, 0]\n    - [0, 0]\n    - [0, 0]\n    - [0, 0]\n    - [0, 0]\n    - [0, 3.2]\n");
  std::fclose(f);
  try {
    play_config(path);
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("outside.yaml: t = "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(": joint 7 at "), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tauguard::fri
