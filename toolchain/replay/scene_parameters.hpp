// The LWR detector's Parameters for a scene, exactly as host_sim's run_scene sets them up
// (scene/detector_settings.hpp: the robot's defaults, then the scene's calibration file,
// filter, families and per-joint parameters). With all_families, every family watches
// every joint instead of the scene's selection: the widest test of the image (every code
// path of the step runs every cycle).
#pragma once

#include "detector/parameters.hpp"
#include "scene/scene_spec.hpp"

namespace tauguard::replay {

// Throws std::runtime_error for a robot other than lwr4, sim::SceneError for a bad scene.
detector::Parameters<7> scene_parameters(const sim::SceneSpec& scene, bool all_families);

}  // namespace tauguard::replay
