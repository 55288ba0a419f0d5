// The detector's parameters of a scene: the robot's documented defaults (passed in), then
// the scene's calibration file, velocity filter, families and per-joint parameters, in
// that order, checked against each other. run_scene builds its detector from them, and
// the MCU replay recorder (toolchain/replay) builds the image's configuration the same way.
#pragma once

#include "tauguard/firmware/detector/parameters.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"

namespace tauguard::sim {

// Throws SceneError naming the scene file, the field and the value. Instantiated for the
// shipped robots' joint counts (6 and 7).
template <int N>
void apply_detector_settings(const SceneSpec& scene, detector::Parameters<N>& p);

}  // namespace tauguard::sim
