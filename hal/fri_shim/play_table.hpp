// A joint trajectory the shim commands (tauguard-fri-shim --play): one joint position per
// FRI cycle, sampled from a tauguard-trajectory-1 file (play_file.hpp) before the run, so
// that the per-datagram processing only indexes a table. Playing is how excitation
// trajectories (tauguard-excitation, docs/identification.md) reach a real LWR through FRI
// while the detector watches; without --play the shim never moves the robot.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "tauguard/hal/fri/fri_layout.hpp"

namespace tauguard::fri {

struct PlayTable {
  std::string file;          // for messages
  double period_s = 1e-3;    // the FRI cycle the table is sampled at; the KRC must run it
  float start_tolerance_rad = 0.005f;  // the robot must stand this close to q[0] to start
  std::vector<std::array<float, kJoints>> q;  // rad, q[k] at t = k period_s
};

// How far the shim has come with its table.
enum class PlayState : std::uint8_t {
  kWaiting = 0,  // mirroring: not yet in command mode, drives off, or not at the start point
  kPlaying,      // commanding q[k], one per accepted datagram
  kStopped,      // a collision, a fault, a rejected datagram or the end of command mode:
                 // holding the last commanded position, never resumed
  kDone,         // the table ended: holding its last point
};
const char* play_state_name(PlayState s);

}  // namespace tauguard::fri
