// A fake KUKA controller (KRC 2) for the FRI shim: it runs the simulated LWR (host_sim's
// plant under a PD controller with gravity compensation, following a slow via-point motion,
// with an optional scheduled push on one link) and plays FRI over UDP: one measurement
// datagram per 1 ms cycle, then it waits for the reply, checks it (size, datagramId,
// packetSize, reflSeqCount, the mirrored joint command, timing) and reads the KRL flags.
// When the collision flag comes it stops the motion (holds where it is), as the KRL
// program would.
//
// With follow_remote the KRC is in FRI command mode instead (tauguard-fri-shim --play): its
// controller follows the joint position of each reply (the reference of the next cycle),
// holding its start until the first command, and no reply is expected to mirror.
//
// Timing never decides success: a reply is waited for up to reply_timeout_s (generous), a
// reply slower than late_s is counted as late, a missing one as missed, and the latency
// figures are reported. By default the cycles run as fast as the replies come (simulated
// time, 1 ms per cycle); real_time paces them at the wall clock's 1 kHz, for the benchmark.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "tauguard/hal/fri/datagrams.hpp"

namespace tauguard::sim {

struct FakeKrcOptions {
  std::string robot_file;  // robots/lwr4.yaml
  std::string address = "127.0.0.1";
  int port = 49938;
  double duration_s = 2.0;
  double period_s = 1e-3;
  std::uint16_t first_seq = 0;
  double reply_timeout_s = 2.0;  // longer: missed
  double late_s = 1e-3;          // longer: late (but used)
  bool real_time = false;
  // The push: a ramp force on a point of a link (1-based), base-frame direction.
  bool collision = true;
  int link = 4;
  Eigen::Vector3d point{0.0, 0.0, 0.0};
  Eigen::Vector3d direction{1.0, 0.0, 0.0};
  double peak_N = 80.0;
  double start_s = 1.0;
  double rise_s = 0.02, hold_s = 0.3, fall_s = 0.02;
  // The KRL indices the shim writes (its --collision-bool, --joint-int, --fault-int).
  int collision_bool = 1, joint_int = 1, fault_int = 2;
  bool stop_on_flag = true;
  bool keep_datagrams = false;  // keep every measurement sent (tests replay them)
  bool follow_remote = false;   // FRI command mode: track the replies' jntPos (see above)
};

struct FakeKrcResult {
  std::uint64_t cycles = 0;
  std::uint64_t replies = 0;       // valid replies to the cycle's own datagram
  std::uint64_t missed = 0;        // no valid reply within reply_timeout_s
  std::uint64_t late = 0;          // valid but slower than late_s
  std::uint64_t stale = 0;         // replies to an earlier datagram (after a miss), discarded
  std::uint64_t malformed = 0;     // wrong size, id, packetSize or non-finite
  std::uint64_t mirror_errors = 0; // jntPos != cmdJntPos + cmdJntPosFriOffset (not with follow_remote)
  std::uint64_t commands_moved = 0;  // follow_remote: replies whose jntPos differs from the previous one
  double max_tracking_error_rad = 0; // follow_remote: max |q - commanded| over joints and cycles
  Eigen::VectorXd q_end;             // the robot's (encoder) position after the last cycle
  std::int64_t contact_cycle = -1; // first cycle whose datagram carries the push
  std::int64_t flag_cycle = -1;    // first cycle whose reply has the collision flag
  int flag_joint = 0;              // the colliding joint in that reply
  std::uint32_t flag_fault_code = 0;
  std::uint32_t max_fault_code = 0;  // OR of the fault codes of every reply
  double latency_median_s = 0, latency_p99_s = 0, latency_max_s = 0;
  double wall_s = 0;
  std::vector<fri::Measurement> sent;  // with keep_datagrams
};

// Throws std::runtime_error naming the problem (robot file, socket).
FakeKrcResult run_fake_krc(const FakeKrcOptions& options);

}  // namespace tauguard::sim
