// The shim's per-datagram processing, without sockets: replies, KRL flags, the detector
// fed from the datagrams, malformed datagrams counted and rejected, monitor-only, the log.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "tauguard/hal/fri/little_endian.hpp"
#include "fri_resting_arm.hpp"
#include "tauguard/formats/log/log_reader.hpp"
#include "tauguard/hal/fri_shim/shim_processor.hpp"

namespace tauguard::fri {
namespace {

using test::RestingArm;

ShimConfig config(CommandedTorque source = CommandedTorque::kSensor) {
  ShimConfig c;
  c.commanded_torque = source;
  c.parameters = shim_parameters(source, "");
  c.collision_bool = 3;
  c.stop_bool = 4;
  c.joint_int = 5;
  c.fault_code_int = 6;
  return c;
}

struct Reply {
  ProcessOutcome outcome;
  Command command;
};

Reply feed(ShimProcessor& p, const std::uint8_t* d, std::size_t n) {
  Reply r;
  std::uint8_t bytes[kCommandSize];
  r.outcome = p.process(d, n, bytes);
  if (r.outcome.reply) {
    EXPECT_TRUE(parse_command(bytes, sizeof bytes, r.command).ok());
  }
  return r;
}
template <class Bytes>
Reply feed(ShimProcessor& p, const Bytes& b) {
  return feed(p, b.data(), b.size());
}

TEST(FriShimProcessor, AnswersEveryDatagramWithTheMirroredCommand) {
  ShimProcessor p(config());
  RestingArm arm;
  for (std::uint16_t s = 65000; s != 200; ++s) {  // across the wrap
    Measurement m = arm.at(s);
    m.cmd_jnt_pos_fri_offset[3] = 0.02f;
    const Reply r = feed(p, test::encoded(m));
    ASSERT_TRUE(r.outcome.reply);
    ASSERT_TRUE(r.outcome.stepped);
    EXPECT_EQ(r.command.head.refl_seq, s);
    EXPECT_EQ(r.command.head.packet_size, kCommandSize);
    EXPECT_EQ(r.command.head.datagram_id, kCommandId);
    EXPECT_FLOAT_EQ(r.command.jnt_pos[3], m.cmd_jnt_pos[3] + 0.02f);
    EXPECT_FALSE(krl_bool(r.command.krl, 3));
    EXPECT_FALSE(krl_bool(r.command.krl, 4)) << "fault code " << krl_int(r.command.krl, 6);
  }
  EXPECT_EQ(p.counters().accepted, 736u);
  EXPECT_EQ(p.counters().rejected(), 0u);
  EXPECT_EQ(p.detector_output().cycle, 736u);
  EXPECT_EQ(p.detector_output().latched_faults, 0u);
}

// The collision flag is in the reply to the very datagram in which the detector declared it.
void expect_flag_at_detection(CommandedTorque source) {
  ShimProcessor p(config(source));
  RestingArm arm;
  arm.push_joint = 1;
  arm.push_from = 300;
  arm.push_Nm = 20.0f;
  // With tau_m = gravity[], the motor observer sees the commanded torque, not the sensors:
  // there the same 20 N m step is applied to the gravity field instead.
  if (source == CommandedTorque::kGravity) arm.push_Nm = 0;
  int flagged_at = -1;
  for (std::uint16_t s = 1; s < 600; ++s) {
    Measurement m = arm.at(s);
    if (source == CommandedTorque::kGravity && s >= 300) m.gravity[1] -= 20.0f;
    const Reply r = feed(p, test::encoded(m));
    const bool flag = krl_bool(r.command.krl, 3);
    if (flag && flagged_at < 0) {
      flagged_at = s;
      EXPECT_EQ(p.detector_output().first_detection_cycle, static_cast<std::uint32_t>(s));
      EXPECT_EQ(krl_int(r.command.krl, 5), 2);  // the pushed joint, 1-based
      EXPECT_TRUE(krl_bool(r.command.krl, 4));
    }
    if (flagged_at >= 0) {
      EXPECT_TRUE(flag) << "latched at " << s;
    }
  }
  ASSERT_GT(flagged_at, 300);
  EXPECT_LT(flagged_at, 360);  // K_I = 20/s: 20 N m crosses about 2.5 N m within ~7 ms
}

TEST(FriShimProcessor, CollisionFlagInTheReplyOfTheDetectionCycleSensorTorque) {
  expect_flag_at_detection(CommandedTorque::kSensor);
}
TEST(FriShimProcessor, CollisionFlagInTheReplyOfTheDetectionCycleGravityTorque) {
  expect_flag_at_detection(CommandedTorque::kGravity);
}

TEST(FriShimProcessor, MonitorOnlyNeverRaisesFlags) {
  ShimConfig c = config();
  c.monitor_only = true;
  ShimProcessor p(c);
  RestingArm arm;
  arm.push_joint = 0;
  arm.push_from = 100;
  arm.push_Nm = -30.0f;
  bool seen = false;
  for (std::uint16_t s = 1; s < 300; ++s) {
    const Reply r = feed(p, arm.bytes(s));
    seen = seen || r.outcome.collision;
    EXPECT_EQ(r.command.krl.bool_data, 0);
    for (int i = 0; i < kKrlValues; ++i) EXPECT_EQ(r.command.krl.int_data[i], 0);
  }
  EXPECT_TRUE(seen);  // detected and reported, not signalled
  EXPECT_TRUE(p.detector_output().detected);
}

TEST(FriShimProcessor, MalformedDatagramsAreCountedAndRejected) {
  ShimProcessor p(config());
  RestingArm arm;
  std::uint16_t s = 1;
  for (; s < 50; ++s) feed(p, arm.bytes(s));
  const std::uint32_t cycles = p.detector_output().cycle;

  auto b = arm.bytes(s);
  EXPECT_FALSE(feed(p, b.data(), 500).outcome.reply);  // truncated: no reply
  std::vector<std::uint8_t> longer(b.begin(), b.end());
  longer.resize(1200);
  EXPECT_FALSE(feed(p, longer).outcome.reply);
  auto wrong_id = b;
  store_u16(wrong_id.data() + off::kDatagramId, 0x2007);
  EXPECT_FALSE(feed(p, wrong_id).outcome.reply);
  auto wrong_size = b;
  store_u16(wrong_size.data() + off::kPacketSize, 915);
  EXPECT_FALSE(feed(p, wrong_size).outcome.reply);
  // Content: answered (the KRC is there), but never given to the detector.
  auto nan = b;
  store_f32(nan.data() + off::kMsrJntPos + 4, std::numeric_limits<float>::quiet_NaN());
  Reply r = feed(p, nan);
  EXPECT_TRUE(r.outcome.reply);
  EXPECT_FALSE(r.outcome.stepped);
  EXPECT_EQ(r.command.head.refl_seq, s);
  EXPECT_TRUE(krl_bool(r.command.krl, 4));  // stop: a fault is latched
  EXPECT_EQ(static_cast<std::uint32_t>(krl_int(r.command.krl, 6)) & kShimFaultContent, kShimFaultContent);
  EXPECT_FALSE(krl_bool(r.command.krl, 3));  // ... but it is no collision
  auto inf = arm.bytes(static_cast<std::uint16_t>(s + 1));
  store_f32(inf.data() + off::kMsrJntTrq, -std::numeric_limits<float>::infinity());
  EXPECT_FALSE(feed(p, inf).outcome.stepped);
  EXPECT_EQ(p.detector_output().cycle, cycles);
  s = static_cast<std::uint16_t>(s + 2);

  // The next datagram continues the sequence; the detector sees the two lost samples.
  b = arm.bytes(s);
  EXPECT_TRUE(feed(p, b).outcome.stepped);
  EXPECT_NE(p.detector_output().latched_faults & detector::kFaultSequenceJump, 0u);
  r = feed(p, b);  // duplicate
  EXPECT_EQ(r.outcome.parse.reason, Rejection::kSequenceRepeat);
  EXPECT_TRUE(r.outcome.reply);
  EXPECT_EQ(static_cast<std::uint32_t>(krl_int(r.command.krl, 6)) & kShimFaultSequence, kShimFaultSequence);
  EXPECT_EQ(feed(p, arm.bytes(static_cast<std::uint16_t>(s - 5))).outcome.parse.reason, Rejection::kSequenceBackward);
  EXPECT_EQ(feed(p, arm.bytes(static_cast<std::uint16_t>(s + 1000))).outcome.parse.reason, Rejection::kSequenceJump);
  EXPECT_TRUE(feed(p, arm.bytes(static_cast<std::uint16_t>(s + 1))).outcome.stepped);  // the stream goes on

  const RejectionCounters& c = p.counters();
  EXPECT_EQ(c.of(Rejection::kTruncated), 1u);
  EXPECT_EQ(c.of(Rejection::kOversized), 1u);
  EXPECT_EQ(c.of(Rejection::kWrongDatagramId), 1u);
  EXPECT_EQ(c.of(Rejection::kWrongPacketSize), 1u);
  EXPECT_EQ(c.of(Rejection::kNonFinite), 2u);
  EXPECT_EQ(c.of(Rejection::kSequenceRepeat), 1u);
  EXPECT_EQ(c.of(Rejection::kSequenceBackward), 1u);
  EXPECT_EQ(c.of(Rejection::kSequenceJump), 1u);
  EXPECT_EQ(c.rejected(), 9u);
  EXPECT_EQ(c.accepted, 51u);
  EXPECT_EQ(p.lost(), 0u);  // the two bad datagrams were received, not lost
  EXPECT_EQ(p.detector_output().cycle, cycles + 2);
}

TEST(FriShimProcessor, ResetBoolFromKrlClearsTheLatches) {
  ShimConfig c = config();
  c.reset_bool = 7;
  ShimProcessor p(c);
  RestingArm arm;
  std::uint16_t s = 1;
  for (; s < 20; ++s) feed(p, arm.bytes(s));
  auto nan = arm.bytes(s);
  store_f32(nan.data() + off::kGravity, std::nanf(""));
  EXPECT_TRUE(feed(p, nan).outcome.stop);
  ++s;
  const ProcessOutcome after = feed(p, arm.bytes(s++)).outcome;  // still latched, and the
  EXPECT_TRUE(after.stop);                                        // detector saw the gap
  EXPECT_EQ(after.fault_code, kShimFaultContent | detector::kFaultSequenceJump);
  Measurement m = arm.at(s++);
  set_krl_bool(m.krl, 7, true);
  const Reply r = feed(p, test::encoded(m));
  EXPECT_FALSE(r.outcome.stop);
  EXPECT_EQ(krl_int(r.command.krl, 6), 0);
}

TEST(FriShimProcessor, FloodOfRandomBytesNeverStallsOrCrashes) {
  ShimProcessor p(config());
  RestingArm arm;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> size_dist(0, 1100), byte(0, 255);
  std::vector<std::uint8_t> junk(1100);
  std::uint16_t s = 1;
  std::uint64_t framing = 0;
  for (int i = 0; i < 20000; ++i) {
    const int n = i % 3 == 0 ? 916 : size_dist(rng);
    for (int k = 0; k < n; ++k) junk[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(byte(rng));
    if (i % 3 == 0) {  // well framed, random content
      store_u16(junk.data() + off::kPacketSize, 916);
      store_u16(junk.data() + off::kDatagramId, kMeasurementId);
    }
    const ProcessOutcome o = feed(p, junk.data(), static_cast<std::size_t>(n)).outcome;
    if (is_framing_rejection(o.parse.reason)) ++framing;
    if (i % 100 == 0) {  // the real stream goes on between the junk
      ASSERT_TRUE(feed(p, arm.bytes(s++)).outcome.stepped) << "at " << i;
    }
  }
  EXPECT_EQ(p.counters().accepted + p.counters().rejected(), 20000u + 200u);
  EXPECT_GE(p.counters().rejected(), 20000u - 10u);  // a random datagram might, in theory, pass
  EXPECT_GT(framing, 13000u);
  EXPECT_GT(p.counters().of(Rejection::kNonFinite) + p.counters().of(Rejection::kBadState), 6000u);
}

TEST(FriShimProcessor, LogIsTheCalibrationFormat) {
  ShimConfig c = config();
  c.log_file = ::testing::TempDir() + "fri_shim_log.csv";
  RestingArm arm;
  {
    ShimProcessor p(c);
    for (std::uint16_t s = 10; s < 160; ++s) feed(p, arm.bytes(s));
    auto bad = arm.bytes(160);
    store_f32(bad.data() + off::kMsrJntPos, 9.0f);
    feed(p, bad);  // rejected: not logged
    p.close_log();
  }
  const calibration::Log log = calibration::read_log(c.log_file);
  EXPECT_EQ(log.header.robot, "lwr4");
  EXPECT_DOUBLE_EQ(log.header.control_period_s, 0.001);
  EXPECT_TRUE(log.header.has_tau_s);
  ASSERT_EQ(log.rows(), 150);
  EXPECT_NEAR(log.t[149], 0.149, 1e-12);
  EXPECT_FLOAT_EQ(static_cast<float>(log.q_at(3, 3)), static_cast<float>(arm.q[3]));
  std::remove(c.log_file.c_str());
}

}  // namespace
}  // namespace tauguard::fri

#include "tauguard/apps/tauguard-fri-shim/shim_options.hpp"

namespace tauguard::fri {
namespace {

ShimOptions parse_args(std::vector<const char*> args) {
  args.insert(args.begin(), "tauguard-fri-shim");
  return parse_shim_options(static_cast<int>(args.size()), args.data());
}

std::string error_of(std::vector<const char*> args) {
  try {
    parse_args(std::move(args));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// --play's state machine (play_table.hpp), datagram by datagram: mirroring until command
// mode with the robot at the start, then one table entry per accepted datagram; a rejected
// datagram stops it for good and the last commanded position is held.
TEST(FriShimProcessor, PlayStartsInCommandModeAndARejectedDatagramStopsIt) {
  RestingArm arm;
  auto table = std::make_shared<PlayTable>();
  table->file = "ramp";
  for (int k = 0; k < 50; ++k) {
    std::array<float, kJoints> q{};
    for (int j = 0; j < kJoints; ++j) q[static_cast<std::size_t>(j)] = static_cast<float>(arm.q[j]);
    q[0] += 1e-4f * static_cast<float>(k);
    table->q.push_back(q);
  }
  ShimConfig c = config();
  c.play = table;
  ShimProcessor p(c);
  std::uint16_t s = 1;
  for (; s < 20; ++s) {  // monitor mode: mirrored
    const Reply r = feed(p, test::encoded(arm.at(s)));
    EXPECT_FALSE(r.outcome.commanded);
    EXPECT_EQ(p.play_state(), PlayState::kWaiting);
  }
  for (int k = 0; k < 10; ++k, ++s) {  // command mode: the table, entry by entry
    Measurement m = arm.at(s);
    m.state = static_cast<std::uint16_t>(FriState::kCommand);
    const Reply r = feed(p, test::encoded(m));
    ASSERT_TRUE(r.outcome.commanded);
    EXPECT_EQ(r.command.jnt_pos[0], table->q[static_cast<std::size_t>(k)][0]) << k;
    EXPECT_EQ(p.play_state(), PlayState::kPlaying);
  }
  EXPECT_EQ(p.played(), 10u);
  Measurement bad = arm.at(s++);
  bad.state = static_cast<std::uint16_t>(FriState::kCommand);
  bad.msr_jnt_pos[2] = std::numeric_limits<float>::quiet_NaN();
  const Reply rejected = feed(p, test::encoded(bad));
  ASSERT_FALSE(rejected.outcome.parse.ok());
  EXPECT_EQ(p.play_state(), PlayState::kStopped);
  EXPECT_EQ(rejected.command.jnt_pos[0], table->q[9][0]);  // held
  for (int k = 0; k < 5; ++k, ++s) {
    Measurement m = arm.at(s);
    m.state = static_cast<std::uint16_t>(FriState::kCommand);
    const Reply r = feed(p, test::encoded(m));
    EXPECT_EQ(r.command.jnt_pos[0], table->q[9][0]);  // never resumed
    EXPECT_EQ(p.play_state(), PlayState::kStopped);
  }
  EXPECT_EQ(p.played(), 10u);
}

TEST(FriShimOptions, ParsesEveryOption) {
  const ShimOptions o = parse_args({"--port", "50001", "--address", "127.0.0.1", "--collision-bool", "7", "--stop-bool",
                                    "8", "--joint-int", "9", "--fault-int", "10", "--reset-bool", "11",
                                    "--commanded-torque", "gravity", "--monitor-only", "--log", "x.csv",
                                    "--stats-every", "2.5", "--calibration", "cal.yaml"});
  EXPECT_EQ(o.port, 50001);
  EXPECT_EQ(o.address, "127.0.0.1");
  EXPECT_EQ(o.shim.collision_bool, 7);
  EXPECT_EQ(o.shim.stop_bool, 8);
  EXPECT_EQ(o.shim.joint_int, 9);
  EXPECT_EQ(o.shim.fault_code_int, 10);
  EXPECT_EQ(o.shim.reset_bool, 11);
  EXPECT_EQ(o.shim.commanded_torque, CommandedTorque::kGravity);
  EXPECT_TRUE(o.shim.monitor_only);
  EXPECT_EQ(o.shim.log_file, "x.csv");
  EXPECT_DOUBLE_EQ(o.stats_every_s, 2.5);
  EXPECT_EQ(o.calibration_file, "cal.yaml");
  EXPECT_EQ(parse_args({}).port, 49938);
  const ShimOptions play = parse_args({"--play", "t.yaml", "--play-robot", "r.yaml", "--play-period", "0.002",
                                       "--play-start-tolerance", "0.01"});
  EXPECT_EQ(play.play_file, "t.yaml");
  EXPECT_EQ(play.play_robot, "r.yaml");
  EXPECT_DOUBLE_EQ(play.play_period_s, 0.002);
  EXPECT_DOUBLE_EQ(play.play_start_tolerance_rad, 0.01);
  EXPECT_EQ(parse_args({}).play_robot, "robots/lwr4.yaml");
}

TEST(FriShimOptions, ErrorsNameTheOptionAndTheValue) {
  EXPECT_EQ(error_of({"--port", "70000"}), "--port: '70000' is not an integer in 0..65535");
  EXPECT_EQ(error_of({"--collision-bool", "17"}), "--collision-bool: '17' is not an integer in 0..16");
  EXPECT_EQ(error_of({"--commanded-torque", "motor"}), "--commanded-torque: 'motor' is not sensor or gravity");
  EXPECT_EQ(error_of({"--stats-every", "-1"}), "--stats-every: '-1' is not a number of seconds >= 0");
  EXPECT_EQ(error_of({"--log"}), "--log needs a value");
  EXPECT_EQ(error_of({"--play-start-tolerance", "x"}), "--play-start-tolerance: 'x' is not a number of rad >= 0");
  EXPECT_EQ(error_of({"--play-period", "0"}), "--play-period: must be > 0");
  EXPECT_EQ(error_of({"--frobnicate"}), "unknown option '--frobnicate'");
  EXPECT_EQ(error_of({"--collision-bool", "2"}), "--stop-bool: 2 is already --collision-bool");
}

TEST(FriShimOptions, MissingCalibrationFileIsNamed) {
  try {
    shim_parameters(CommandedTorque::kSensor, "/nonexistent/cal.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/cal.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tauguard::fri
