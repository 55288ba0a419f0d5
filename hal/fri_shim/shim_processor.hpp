// The FRI shim's work on one datagram, without sockets: validate it, step the detector
// with it, and build the reply with the KRL flags. The UDP loop (udp_server.hpp) only moves
// bytes; everything that decides is here, so the tests drive it datagram by datagram.
//
//   framing rejected (size, id, packetSize)     counted; no reply (not a KRC measurement)
//   content or sequence rejected                counted; fault flag latched; the data never
//                                               reaches the detector; the reply mirrors the
//                                               last accepted datagram (none before the first)
//   accepted                                    detector stepped; mirrored reply with flags
//
// With a PlayTable (--play) the reply commands the table's positions instead of mirroring,
// from the first accepted datagram in command mode, all drives on, with the robot at the
// table's first point, one entry per accepted datagram; a collision, a fault, a rejected
// datagram or the end of command mode stops it for good (the last commanded position is
// held), and the end of the table holds its last point (play_table.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "tauguard/firmware/detector/detector.hpp"
#include "lwr4/lwr4_detector.hpp"
#include "tauguard/firmware/detector/parameters.hpp"
#include "tauguard/hal/fri/command_codec.hpp"
#include "tauguard/hal/fri/measurement_codec.hpp"
#include "tauguard/hal/fri/sequence_tracker.hpp"
#include "tauguard/hal/fri_shim/play_table.hpp"

namespace tauguard::calibration {
class LogWriter;
}

namespace tauguard::fri {

// Which FRI field is the detector's tau_m, the torque of the momentum observer (eq. 4.4).
enum class CommandedTorque : std::uint8_t {
  // msrJntTrq, the joint torque sensors: meaningful in every FRI control mode. The sensor
  // sits on the link side of the motor friction, so the detector's motor-side friction model
  // is replaced by its link-side one (Table 2.3) for this observer.
  kSensor = 0,
  // gravity + addJntTrq: what the KRC commands in joint impedance mode with zero stiffness
  // and damping (the thesis's tau_m on the LWR). The shim sends addJntTrq = 0, so this is
  // gravity[]; valid only in that mode.
  kGravity,
};
const char* commanded_torque_name(CommandedTorque c);

// Shim-side fault bits in the KRL fault code, above the detector's Fault bits (0..6).
inline constexpr std::uint32_t kShimFaultContent = 1u << 8;   // a datagram failed a content check
inline constexpr std::uint32_t kShimFaultSequence = 1u << 9;  // a datagram repeated, went backward or jumped

struct ShimConfig {
  // KRL indices (1..16) in the command datagram's $FRI_FRM_BOOL / $FRI_FRM_INT; 0 = unused.
  int collision_bool = 1;  // the latched collision
  int stop_bool = 2;       // collision or any latched fault: the robot program should stop
  int joint_int = 1;       // the colliding joint (1..7) at detection, 0 none
  int fault_code_int = 2;  // detector fault bits | shim fault bits (kShimFault*), latched
  // $FRI_TO_BOOL index in the measurement (1..16) with which KRL clears the latches; 0 = none.
  int reset_bool = 0;
  bool monitor_only = false;  // never raise any flag: the KRL block of every reply stays zero
  CommandedTorque commanded_torque = CommandedTorque::kSensor;
  PlausibleRanges ranges = lwr4_plausible_ranges();
  detector::Parameters<kJoints> parameters = {};  // from shim_parameters()
  std::string log_file;  // non-empty: tauguard-log-1 of every accepted datagram
  std::shared_ptr<const PlayTable> play;  // set: command this trajectory (--play)
};

// The detector's parameters: the LWR's shipped defaults, then (if given) the calibration
// file, then the commanded-torque source's friction adjustment. Throws std::runtime_error
// naming the file and the problem.
detector::Parameters<kJoints> shim_parameters(CommandedTorque source, const std::string& calibration_file);

struct ProcessOutcome {
  bool reply = false;      // `reply` holds kCommandSize bytes to send back
  ParseResult parse;       // the codec's verdict (sequence rejections are reported here too)
  bool stepped = false;    // the detector ran on this datagram
  bool collision = false;  // the flags as sent (also computed in monitor-only mode)
  bool stop = false;
  int joint = 0;
  std::uint32_t fault_code = 0;
  bool commanded = false;  // the reply commands the play table (or holds its position), not a mirror
};

class ShimProcessor {
 public:
  using Arith = detector::FixedArith;
  using Model = detector::models::lwr4::Model<Arith>;
  using Det = detector::Detector<Arith, Model>;

  explicit ShimProcessor(const ShimConfig& config);
  ~ShimProcessor();
  ShimProcessor(const ShimProcessor&) = delete;
  ShimProcessor& operator=(const ShimProcessor&) = delete;

  ProcessOutcome process(const std::uint8_t* data, std::size_t size, std::uint8_t* reply);
  void close_log();  // flushes the log; throws std::runtime_error on a failed write

  const RejectionCounters& counters() const { return counters_; }
  const Det::OutputT& detector_output() const { return detector_->output(); }
  std::uint64_t replies() const { return replies_; }
  std::uint64_t lost() const { return sequence_.lost(); }
  const ShimConfig& config() const { return config_; }
  PlayState play_state() const { return play_state_; }
  std::size_t played() const { return play_index_; }  // table entries commanded so far

 private:
  void step_detector(const Measurement& m);
  void log_row(const Measurement& m);
  void fill_flags(Command& c, ProcessOutcome& o) const;
  // The play table's command for this reply (play_table.hpp): writes c.jnt_pos, or leaves
  // the mirror in place while waiting.
  void play(const Measurement& m, bool accepted, Command& c, ProcessOutcome& o);

  ShimConfig config_;
  std::unique_ptr<detector::Config<Arith, kJoints>> det_config_;
  std::unique_ptr<Det> detector_;
  SequenceTracker sequence_;
  RejectionCounters counters_;
  Measurement scratch_;
  Measurement last_good_;  // the last accepted datagram: what rejected ones' replies mirror
  bool has_good_ = false;
  std::uint16_t send_seq_ = 0;
  std::uint64_t replies_ = 0;
  std::uint32_t shim_faults_ = 0;
  int joint_at_detection_ = 0;
  bool was_collision_ = false;
  std::unique_ptr<calibration::LogWriter> log_;
  double log_period_ = 0;
  std::uint32_t log_first_seq_ = 0;
  PlayState play_state_ = PlayState::kWaiting;
  std::size_t play_index_ = 0;
  std::array<float, kJoints> play_hold_{};  // the last commanded position
};

}  // namespace tauguard::fri
