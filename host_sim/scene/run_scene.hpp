// Running a scene: the plant under its controller follows the trajectory, the collisions
// push on it, and the firmware detector (the same sources as the MCU build, fed through the
// same Input structure at the control rate) watches the quantised sensor data. Every cycle
// is scored against the ground truth (scene/score.hpp) and, decimated, traced for plots.
#pragma once

#include <cstdint>
#include <string>

#include "tauguard/firmware/detector/config.hpp"
#include "tauguard/firmware/detector/io.hpp"
#include "tauguard/formats/trajectory/trajectory.hpp"
#include "tauguard/host_sim/scene/plots.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"
#include "tauguard/host_sim/scene/score.hpp"
#include "tauguard/host_sim/scene/trace.hpp"

namespace tauguard::sim {

class CanFaultSchedule;

// A view of the detector inside the run, cycle by cycle (the target-in-the-loop recorder of
// toolchain/replay/ records the scene's own Config, Inputs and Outputs with it): configured()
// once with the quantised Config before the first cycle, then cycle() after every step. The
// tap given in RunOptions must be a DetectorTap of the run's arithmetic and the robot's
// joint count; run_scene refuses any other.
class DetectorTapBase {
 public:
  virtual ~DetectorTapBase() = default;
};
template <class Arith, int N>
class DetectorTap : public DetectorTapBase {
 public:
  virtual void configured(const detector::Config<Arith, N>& config) = 0;
  virtual void cycle(const detector::Input<Arith, N>& in, const detector::Output<Arith, N>& out) = 0;
};

// How the sensor data reaches the detector.
enum class SensorBus {
  kDirect,  // the Input filled from the plant's measurement, quantised to the detector's formats
  kCan,     // emulated joint modules on the in-process CAN bus (host_sim/can_link/): the
            // protocol's frames, checks and formats (Q28 rad, Q7 N m), and the stop broadcast
};

struct RunOptions {
  bool fixed_point = true;   // false: the detector's double-precision twin
  bool record_trace = true;
  int trace_points = 20000;  // at most about this many traced cycles
  bool progress = true;      // a progress line on stderr for runs longer than a few seconds
  double duration_s = 0;     // > 0 overrides the scene's duration
  std::string reaction;      // non-empty overrides the scene's reaction
  // Non-empty: write what the detector's Input receives each cycle to this tauguard-log-1
  // file (formats/log/log_format.hpp). Scenes only: campaign runs would share it.
  std::string log_file;
  // Non-null: this trajectory instead of the scene's file (campaigns draw one per run).
  const Trajectory* trajectory = nullptr;
  SensorBus bus = SensorBus::kDirect;
  // Non-null (bus kCan): inject the schedule's communication errors into the CAN traffic and
  // check every cycle (can_link/fault_campaign.hpp). The reaction is then "none": the robot
  // keeps moving, and the detector is reset after each injection's window.
  CanFaultSchedule* can_faults = nullptr;
  DetectorTapBase* detector_tap = nullptr;  // non-null: see DetectorTap
};

struct RunResult {
  ScoreResult score;
  Trace trace;
  PlotRequest plot;          // which joints each family watches (out_dir, scene unset)
  std::string robot;
  double simulated_s = 0;
  double wall_s = 0;
  std::uint64_t cycles = 0;
  std::uint32_t faults_seen = 0;  // OR of the detector's fault bits over the run
  std::uint64_t fault_cycles = 0; // cycles with any fault bit
  double peak_contact_force_N = 0;
  bool reacted = false;            // the reaction was triggered (bus kCan: by the modules' stop)
  double reaction_time_s = 0;
  std::uint64_t can_frames = 0;    // bus kCan: joint frames the gateway passed to the co-processor
  std::uint64_t can_fault_cycles = 0;  // bus kCan: cycles with a non-zero receiver fault code
};

// Throws SceneError (bad scene) or std::runtime_error (e.g. a robot without a detector).
RunResult run_scene(const SceneSpec& scene, const RunOptions& options);

// Robots of the build's registry (tauguard_robots.hpp, docs/detector-file.md).
const char* supported_robots();
// Whether run_scene has a detector for the robot (detector model) `name`.
bool is_built_robot(const std::string& name);

}  // namespace tauguard::sim
